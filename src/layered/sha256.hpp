// SHA-256 (FIPS 180-4) of a file's bytes: the fingerprint the stack manifest keeps of each frozen
// result, so a later run can tell that a result it builds on is the one that was learned.
#pragma once

#include <filesystem>
#include <string>
#include <string_view>

namespace laylearn {

std::string sha256_hex(std::string_view bytes);  // 64 lowercase hex digits
// Throws InputError when the file cannot be read.
std::string sha256_file(const std::filesystem::path& file);

}  // namespace laylearn
