#include "core/errors.hpp"

#include "core/excerpt.hpp"

namespace laylearn {
namespace {
// The parts quote input (input_place below too): each is cut and escaped, so no message carries a
// whole file or raw control characters (the callers quote values as excerpts already; this is the
// last guard).
std::string complaint_of(const std::string& key, const std::string& expected,
                         const std::string& found) {
  std::string out;
  if (!key.empty()) out += "key '" + excerpt(key, 160) + "': ";
  out += "expected " + excerpt(expected, 1000) + ", found " + excerpt(found, 600);
  return out;
}

std::string cut(const std::string& message) {
  return message.size() > 2000 ? message.substr(0, 2000) + "..." : message;
}
}  // namespace

std::string input_place(const std::string& file, int line) {
  std::string where = file.empty() ? std::string("<input>") : excerpt(file, 1000);
  if (line >= 0) where += ":" + std::to_string(line + 1);
  return where;
}

InputError::InputError(std::string file, std::string key, std::string expected, std::string found,
                       int line)
    : InputError(file, key, line, Complaint{complaint_of(key, expected, found)}) {}

InputError::InputError(std::string file, std::string key, int line, Complaint complaint)
    : std::runtime_error(input_place(file, line) + ": " + complaint.text),
      file_(std::move(file)),
      key_(std::move(key)),
      complaint_(std::move(complaint.text)),
      line_(line) {}

InputError::InputError(const std::string& message)
    : std::runtime_error(cut(message)), complaint_(cut(message)) {}

}  // namespace laylearn
