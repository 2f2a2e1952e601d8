#include "core/sha256.hpp"

#include <gtest/gtest.h>

#include <random>
#include <string>

namespace laylearn {
namespace {

TEST(Sha256, PiecesInAnyCutsGiveTheDigestOfTheWhole) {
  std::mt19937 rng(11);
  for (std::size_t length : {0u, 1u, 55u, 56u, 63u, 64u, 65u, 119u, 120u, 128u, 1000u, 70000u}) {
    std::string bytes(length, '\0');
    for (char& c : bytes) c = static_cast<char>(rng() & 0xff);
    const std::string whole = sha256_hex(bytes);
    Sha256 pieces;
    std::size_t at = 0;
    while (at < bytes.size()) {
      const std::size_t n = std::min<std::size_t>(bytes.size() - at, rng() % 150);
      pieces.update(std::string_view(bytes).substr(at, n));
      at += n;
      // The digest so far can be read at any point without disturbing what follows.
      EXPECT_EQ(pieces.hex(), sha256_hex(std::string_view(bytes).substr(0, at)));
    }
    EXPECT_EQ(pieces.hex(), whole) << length;
    EXPECT_EQ(pieces.size(), length);
  }
  // The million-'a' vector of FIPS 180-2, fed in uneven pieces.
  Sha256 million;
  for (int i = 0; i < 1000; ++i) million.update(std::string(i % 2 ? 999 : 1001, 'a'));
  EXPECT_EQ(million.hex(), "cdc76e5c9914fb9281a1c7e284d73e67f1809a48a497200e046d39ccc7112cd0");
}

}  // namespace
}  // namespace laylearn
