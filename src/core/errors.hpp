// Errors the program reports to its user.
#pragma once

#include <stdexcept>
#include <string>

namespace laylearn {

// Bad input (a config, policy, gait or checkpoint file, or a command-line value): the program
// stops before doing any work, prints what() and exits with status 2. The message always names
// the file, the key (and the line where known), what was expected and what was found.
class InputError : public std::runtime_error {
 public:
  InputError(std::string file, std::string key, std::string expected, std::string found,
             int line = -1);
  // A message already formatted by the caller (for errors that have no key, such as a file that
  // cannot be opened).
  explicit InputError(const std::string& message);

  const std::string& file() const { return file_; }
  const std::string& key() const { return key_; }
  int line() const { return line_; }
  // The message without its "FILE:LINE: " place (all of it for a message formatted by the
  // caller), for a caller that tells the user the place in other words.
  const std::string& complaint() const { return complaint_; }

 private:
  struct Complaint {
    std::string text;
  };
  InputError(std::string file, std::string key, int line, Complaint complaint);

  std::string file_, key_, complaint_;
  int line_ = -1;
};

// Where a message's input is: "FILE:LINE" (LINE 1-based; a 0-based line below 0 means unknown,
// and an empty file is "<input>"), the file name cut as every message's parts are.
std::string input_place(const std::string& file, int line);

// The exit status for bad input, used by every command.
inline constexpr int kExitBadInput = 2;

}  // namespace laylearn
