#include "core/jsonl_log.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <fstream>
#include <iterator>
#include <system_error>

namespace laylearn {
namespace {
[[noreturn]] void fail(const std::string& what, const std::filesystem::path& p) {
  throw std::system_error(errno, std::generic_category(), what + " " + p.string());
}

// Feeds the file's bytes to `digest`; returns how many there were.
std::uint64_t read_into(const std::filesystem::path& path, Sha256* digest) {
  const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) {
    if (errno == ENOENT) return 0;
    fail("cannot open", path);
  }
  std::uint64_t total = 0;
  char chunk[65536];
  for (;;) {
    const ssize_t n = ::read(fd, chunk, sizeof chunk);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) {
      ::close(fd);
      fail("cannot read", path);
    }
    if (n == 0) break;
    if (digest) digest->update(std::string_view(chunk, static_cast<std::size_t>(n)));
    total += static_cast<std::uint64_t>(n);
  }
  ::close(fd);
  return total;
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
  if (size_ > 0) {
    try {
      size_ = read_into(path, &digest_);
    } catch (...) {
      ::close(fd_);
      throw;
    }
  }
}

JsonlLog::~JsonlLog() {
  if (fd_ >= 0) ::close(fd_);
}

// One write() per line: with O_APPEND the line lands whole at the end, and a kill can at worst
// cut the last line short (cut_torn_last_line, or resume's cut to the checkpoint's length).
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
  digest_.update(data);
}

void JsonlLog::sync() {
  if (::fsync(fd_) != 0) fail("cannot fsync", path_);
}

std::uint64_t whole_lines_length(std::string_view text) {
  const std::size_t nl = text.rfind('\n');
  return nl == std::string_view::npos ? 0 : nl + 1;
}

std::uint64_t cut_torn_last_line(const std::filesystem::path& path) {
  std::error_code ec;
  if (!std::filesystem::exists(path, ec)) return 0;
  const std::uint64_t size = std::filesystem::file_size(path);
  if (size == 0) return 0;
  // Only the tail after the last newline is read: look back in growing steps.
  const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) fail("cannot open", path);
  std::uint64_t keep = 0;
  std::string tail;
  for (std::uint64_t back = 4096;; back *= 4) {
    const std::uint64_t from = back >= size ? 0 : size - back;
    tail.assign(size - from, '\0');
    std::size_t got = 0;
    while (got < tail.size()) {
      const ssize_t n =
          ::pread(fd, tail.data() + got, tail.size() - got, static_cast<off_t>(from + got));
      if (n < 0 && errno == EINTR) continue;
      if (n <= 0) {
        ::close(fd);
        fail("cannot read", path);
      }
      got += static_cast<std::size_t>(n);
    }
    const std::uint64_t whole = whole_lines_length(tail);
    if (whole > 0 || from == 0) {
      keep = from + whole;
      break;
    }
  }
  ::close(fd);
  if (keep == size) return 0;
  std::filesystem::resize_file(path, keep);
  return size - keep;
}

std::vector<nlohmann::json> read_jsonl_objects(const std::filesystem::path& file,
                                               const std::string& expected) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw InputError(file.string(), "", "a readable log", "no such file or no permission");
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  std::vector<nlohmann::json> out;
  for_each_jsonl_object<nlohmann::json>(text, file.string(), expected,
                                        [&](nlohmann::json&& j, std::int64_t) {
                                          out.push_back(std::move(j));
                                        });
  return out;
}

}  // namespace laylearn
