#include "layered/jsonl_log.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <system_error>

namespace laylearn {
namespace {
[[noreturn]] void fail(const std::string& what, const std::filesystem::path& p) {
  throw std::system_error(errno, std::generic_category(), what + " " + p.string());
}
}  // namespace

JsonlLog::JsonlLog(const std::filesystem::path& path) : path_(path) {
  fd_ = ::open(path.c_str(), O_WRONLY | O_CREAT | O_APPEND | O_CLOEXEC, 0644);
  if (fd_ < 0) fail("cannot open", path);
  struct stat st {};
  if (::fstat(fd_, &st) != 0) {
    ::close(fd_);
    fail("cannot stat", path);
  }
  size_ = static_cast<std::uint64_t>(st.st_size);
}

JsonlLog::~JsonlLog() {
  if (fd_ >= 0) ::close(fd_);
}

// One write() per line: with O_APPEND the line lands whole at the end, and a kill can at worst
// cut the last line short (resume truncates to the checkpoint's length anyway).
void JsonlLog::append(const std::string& line) {
  std::string data = line + "\n";
  std::size_t done = 0;
  while (done < data.size()) {
    const ssize_t n = ::write(fd_, data.data() + done, data.size() - done);
    if (n < 0) {
      if (errno == EINTR) continue;
      fail("cannot write", path_);
    }
    done += static_cast<std::size_t>(n);
  }
  size_ += data.size();
}

void JsonlLog::sync() {
  if (::fsync(fd_) != 0) fail("cannot fsync", path_);
}

}  // namespace laylearn
