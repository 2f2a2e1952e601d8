// Where the project's data (models/, configs/) is found at run time (docs/library.md).
#pragma once

#include <filesystem>
#include <string>

namespace laylearn {

// The data folder, holding models/ and configs/:
//   1. $LAYLEARN_DATA_DIR, if set and not empty;
//   2. else <prefix>/share/laylearn, if the running program is <prefix>/bin/<name> and that
//      folder exists (an installed laylearn, `cmake --install`);
//   3. else the source tree the library was built from (the build-tree case).
std::filesystem::path data_dir();

// The rule above with its inputs given: `env` is $LAYLEARN_DATA_DIR (nullptr when unset),
// `executable` the running program's path (empty when unknown), `source_dir` the source tree.
std::filesystem::path resolve_data_dir(const char* env, const std::filesystem::path& executable,
                                       const std::filesystem::path& source_dir);

// The running program's path (/proc/self/exe), empty when it cannot be read.
std::filesystem::path executable_path();

}  // namespace laylearn
