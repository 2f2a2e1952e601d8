// Deterministic derivation of random streams from the run seed (docs/seeding.md).
#pragma once

#include <cstdint>
#include <string_view>

namespace laylearn {

// A node in a tree of seeds. The root is the run seed; every child is a pure function of its
// parent and a label (a string such as a layer name, or a number such as an iteration). A trial's
// stream is Seed(run).child(layer).child(iteration).child(policy).child(trial): it never depends
// on which robot or thread runs it, nor on the clock.
class Seed {
 public:
  constexpr explicit Seed(std::uint64_t value) : value_(value) {}
  Seed child(std::uint64_t label) const;
  Seed child(std::string_view label) const;
  std::uint64_t value() const { return value_; }
  bool operator==(const Seed&) const = default;

 private:
  std::uint64_t value_;
};

// SplitMix64's finaliser (Steele, Lea & Flood 2014): a bijective 64-bit mixer.
std::uint64_t splitmix64(std::uint64_t x);
// FNV-1a over the bytes of a string.
std::uint64_t fnv1a64(std::string_view s);

}  // namespace laylearn
