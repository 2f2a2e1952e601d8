#include "core/errors.hpp"

namespace laylearn {
namespace {
std::string format(const std::string& file, const std::string& key, const std::string& expected,
                   const std::string& found, int line) {
  std::string where = file.empty() ? std::string("<input>") : file;
  if (line >= 0) where += ":" + std::to_string(line + 1);
  std::string out = where + ": ";
  if (!key.empty()) out += "key '" + key + "': ";
  out += "expected " + expected + ", found " + found;
  return out;
}
}  // namespace

InputError::InputError(std::string file, std::string key, std::string expected, std::string found,
                       int line)
    : std::runtime_error(format(file, key, expected, found, line)),
      file_(std::move(file)),
      key_(std::move(key)),
      line_(line) {}

InputError::InputError(const std::string& message) : std::runtime_error(message) {}

}  // namespace laylearn
