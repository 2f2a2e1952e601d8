#include "core/data_dir.hpp"

#include <cstdlib>
#include <system_error>

namespace laylearn {

std::filesystem::path resolve_data_dir(const char* env, const std::filesystem::path& executable,
                                       const std::filesystem::path& source_dir) {
  if (env != nullptr && *env != '\0') return env;
  if (!executable.empty()) {
    const std::filesystem::path bin = executable.parent_path();
    if (bin.filename() == "bin") {
      const std::filesystem::path installed = bin.parent_path() / "share" / "laylearn";
      std::error_code ec;
      if (std::filesystem::is_directory(installed, ec)) return installed;
    }
  }
  return source_dir;
}

std::filesystem::path executable_path() {
  std::error_code ec;
  std::filesystem::path p = std::filesystem::read_symlink("/proc/self/exe", ec);
  return ec ? std::filesystem::path() : p;
}

std::filesystem::path data_dir() {
  return resolve_data_dir(std::getenv("LAYLEARN_DATA_DIR"), executable_path(),
                          LAYLEARN_SOURCE_DIR);
}

}  // namespace laylearn
