// An append-only log of JSON lines that survives SIGKILL: every line is handed to the kernel as
// soon as it is written (flush), and made durable (fsync) when the run takes a checkpoint. The
// log keeps the SHA-256 of its bytes, which a checkpoint records for the prefix it vouches for.
// And the one way logs are read back (for_each_jsonl_object, below).
#pragma once

#include <nlohmann/json.hpp>

#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include "core/errors.hpp"
#include "core/sha256.hpp"

namespace laylearn {

class JsonlLog {
 public:
  // Opens for appending, creating the file when missing (an existing file is read once, for its
  // digest).
  explicit JsonlLog(const std::filesystem::path& path);
  ~JsonlLog();
  JsonlLog(const JsonlLog&) = delete;
  JsonlLog& operator=(const JsonlLog&) = delete;

  void append(const std::string& line);         // adds the newline
  void sync();                                  // fsync
  std::uint64_t size() const { return size_; }  // bytes in the file
  std::string sha256() const { return digest_.hex(); }  // of those bytes
  const std::filesystem::path& path() const { return path_; }

 private:
  std::filesystem::path path_;
  int fd_ = -1;
  std::uint64_t size_ = 0;
  Sha256 digest_;
};

// The length of `text` up to and including its last newline: what is left when a torn last line
// (a kill while it was being written) is cut off.
std::uint64_t whole_lines_length(std::string_view text);

// Reading a log, the one rule (docs/run-directory.md, "Reading the logs"): every whole line is
// one JSON object; a last line without its newline is torn (the program was killed while writing
// it, and nothing counted it), so it is never read as data: readers skip it, --resume cuts it
// off (cut_torn_last_line), and the prefix a checkpoint vouches for cannot hold one.
// Calls each(object, line number from 1) for every whole line of `text`; a line that is not a
// JSON object is an InputError at "FILE:N" saying it should be `expected`.
template <class Json, class Each>
void for_each_jsonl_object(std::string_view text, const std::string& file,
                           const std::string& expected, Each each) {
  const std::string_view whole = text.substr(0, whole_lines_length(text));
  std::size_t pos = 0;
  for (std::int64_t n = 1; pos < whole.size(); ++n) {
    const std::size_t end = whole.find('\n', pos);
    Json j = Json::parse(whole.substr(pos, end - pos), nullptr, false);
    if (j.is_discarded() || !j.is_object()) {
      throw InputError(file + ":" + std::to_string(n), "", expected, "a line that is not one");
    }
    each(std::move(j), n);
    pos = end + 1;
  }
}
// The whole file read by that rule (a missing file: InputError).
std::vector<nlohmann::json> read_jsonl_objects(const std::filesystem::path& file,
                                               const std::string& expected);

// The one repair made to any log: a last line without its newline is cut off (the kill came
// while it was written; nothing counted it). Returns the bytes cut (0 for a missing file).
std::uint64_t cut_torn_last_line(const std::filesystem::path& path);

}  // namespace laylearn
