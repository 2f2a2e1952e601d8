#include "core/seed.hpp"

namespace laylearn {

std::uint64_t splitmix64(std::uint64_t x) {
  x += 0x9e3779b97f4a7c15ULL;
  x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ULL;
  x = (x ^ (x >> 27)) * 0x94d049bb133111ebULL;
  return x ^ (x >> 31);
}

std::uint64_t fnv1a64(std::string_view s) {
  std::uint64_t h = 0xcbf29ce484222325ULL;
  for (unsigned char c : s) {
    h ^= c;
    h *= 0x100000001b3ULL;
  }
  return h;
}

// Numeric and string labels are tagged differently so child(5) and child("5") differ.
Seed Seed::child(std::uint64_t label) const {
  return Seed(splitmix64(value_ ^ splitmix64(label ^ 0x6e756d6265720000ULL)));
}
Seed Seed::child(std::string_view label) const {
  return Seed(splitmix64(value_ ^ splitmix64(fnv1a64(label) ^ 0x737472696e670000ULL)));
}

}  // namespace laylearn
