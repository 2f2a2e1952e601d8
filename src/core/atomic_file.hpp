// Writing files so that a crash (even SIGKILL or power loss) leaves the old contents or the new
// ones, never a mixture: temp file in the same folder, fsync, rename over the target, fsync the
// folder (the rename is only durable once the directory entry is on disk).
#pragma once

#include <filesystem>
#include <string_view>

namespace laylearn {

// Throws std::system_error (naming the path) when the file system refuses.
void write_file_atomically(const std::filesystem::path& path, std::string_view contents);
void fsync_directory(const std::filesystem::path& dir);

}  // namespace laylearn
