#include "core/output_directory.hpp"

#include <string>
#include <system_error>

#include "core/errors.hpp"
#include "core/excerpt.hpp"

namespace laylearn {
namespace fs = std::filesystem;

void check_new_output_directory(const fs::path& dir, std::string_view kind,
                                std::initializer_list<fs::path> markers) {
  const std::string where = dir.string(), what(kind);
  std::error_code ec;
  if (!fs::exists(dir, ec)) {
    // It will be made: its nearest existing ancestor must be a folder.
    fs::path p = fs::absolute(dir, ec).parent_path();
    while (!p.empty() && p != p.root_path() && !fs::exists(p, ec)) p = p.parent_path();
    if (!fs::is_directory(p, ec)) {
      throw InputError(where, "--out", "a directory that can be made",
                       quote_input(p.string(), 300) + " in its path, which is not a directory");
    }
    return;
  }
  if (!fs::is_directory(dir, ec)) {
    throw InputError(where, "--out", "a new or empty directory", "a file that is not a directory");
  }
  for (const fs::path& marker : markers) {
    if (fs::exists(marker, ec)) {
      throw InputError(where, "--out",
                       "a new or empty directory (add --resume to continue the " + what + " in it)",
                       "a directory that already holds a " + what);
    }
  }
  if (!fs::is_empty(dir, ec)) {
    throw InputError(where, "--out", "a new or empty directory", "a directory holding other files");
  }
}

void check_resume_directory(const fs::path& dir, std::string_view kind, const fs::path& marker) {
  std::error_code ec;
  const bool is_dir = fs::is_directory(dir, ec);
  if (is_dir && fs::exists(marker, ec)) return;
  throw InputError(dir.string(), "--resume", "a " + std::string(kind) + " directory to resume",
                   is_dir ? "no " + marker.filename().string() + " in it" : "no such directory");
}

}  // namespace laylearn
