// A random generator whose draws and saved state are the same on every platform.
#pragma once

#include <cstdint>
#include <random>
#include <string>

#include "core/seed.hpp"

namespace laylearn {

// std::mt19937_64 is fully specified by the standard, but the standard distributions are not
// (libstdc++ and libc++ differ), so the draws are made here from the raw 64-bit output.
class Rng {
 public:
  explicit Rng(Seed seed) : engine_(seed.value()) {}
  explicit Rng(std::uint64_t seed) : engine_(seed) {}

  std::uint64_t next_u64() { return engine_(); }
  double uniform01();                      // [0, 1), 53 random bits
  double uniform(double lo, double hi);    // [lo, hi)
  std::uint64_t below(std::uint64_t n);    // uniform in {0..n-1}, unbiased; n > 0
  int sign();                              // -1, 0 or +1, each with probability 1/3
  double normal();                         // standard normal (Marsaglia's polar method)
  double normal(double mean, double sd) { return mean + sd * normal(); }
  bool bernoulli(double p) { return uniform01() < p; }

  // The whole state as text (engine and the cached normal), and back.
  std::string save() const;
  void load(const std::string& state);  // throws std::invalid_argument on malformed text

  bool operator==(const Rng& o) const;

 private:
  std::mt19937_64 engine_;
  bool has_spare_ = false;
  double spare_ = 0;
};

}  // namespace laylearn
