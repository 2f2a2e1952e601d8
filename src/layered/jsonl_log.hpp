// An append-only log of JSON lines that survives SIGKILL: every line is handed to the kernel as
// soon as it is written (flush), and made durable (fsync) when the run takes a checkpoint.
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>

namespace laylearn {

class JsonlLog {
 public:
  // Opens for appending, creating the file when missing.
  explicit JsonlLog(const std::filesystem::path& path);
  ~JsonlLog();
  JsonlLog(const JsonlLog&) = delete;
  JsonlLog& operator=(const JsonlLog&) = delete;

  void append(const std::string& line);         // adds the newline
  void sync();                                  // fsync
  std::uint64_t size() const { return size_; }  // bytes in the file
  const std::filesystem::path& path() const { return path_; }

 private:
  std::filesystem::path path_;
  int fd_ = -1;
  std::uint64_t size_ = 0;
};

}  // namespace laylearn
