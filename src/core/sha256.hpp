// SHA-256 (FIPS 180-4) of a file's bytes: the fingerprint the stack manifest keeps of each frozen
// result, so a later run can tell that a result it builds on is the one that was learned, and
// the one a checkpoint keeps of itself and of the log prefixes it vouches for.
#pragma once

#include <array>
#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>

namespace laylearn {

// The digest of bytes handed over piece by piece (a log as it grows).
class Sha256 {
 public:
  void update(std::string_view bytes);
  std::string hex() const;  // of everything so far; more may be added after
  std::uint64_t size() const { return bytes_; }

 private:
  std::array<std::uint32_t, 8> h_ = {0x6a09e667, 0xbb67ae85, 0x3c6ef372, 0xa54ff53a,
                                     0x510e527f, 0x9b05688c, 0x1f83d9ab, 0x5be0cd19};
  std::array<unsigned char, 64> block_{};
  std::size_t fill_ = 0;  // bytes waiting in block_
  std::uint64_t bytes_ = 0;
};

std::string sha256_hex(std::string_view bytes);  // 64 lowercase hex digits
// Throws InputError when the file cannot be read.
std::string sha256_file(const std::filesystem::path& file);

}  // namespace laylearn
