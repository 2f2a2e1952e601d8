#include "core/data_dir.hpp"

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <string>
#include <unistd.h>

namespace laylearn {
namespace {

namespace fs = std::filesystem;

// A throwaway prefix with bin/ and, when asked, share/laylearn/.
struct Prefix {
  explicit Prefix(bool with_data) {
    root = fs::temp_directory_path() / ("laylearn-data-dir-test-" + std::to_string(::getpid()));
    fs::remove_all(root);
    fs::create_directories(root / "bin");
    if (with_data) fs::create_directories(root / "share" / "laylearn");
  }
  ~Prefix() { fs::remove_all(root); }
  fs::path root;
};

const fs::path kSource = "/src/laylearn";

TEST(DataDir, TheEnvironmentVariableWinsOverEverything) {
  Prefix p(true);
  EXPECT_EQ(resolve_data_dir("/elsewhere", p.root / "bin" / "laylearn", kSource), "/elsewhere");
}

TEST(DataDir, AnEmptyEnvironmentVariableCountsAsUnset) {
  EXPECT_EQ(resolve_data_dir("", "/no/such/bin/laylearn", kSource), kSource);
}

TEST(DataDir, AProgramInPrefixBinReadsPrefixShareLaylearn) {
  Prefix p(true);
  EXPECT_EQ(resolve_data_dir(nullptr, p.root / "bin" / "laylearn", kSource),
            p.root / "share" / "laylearn");
}

TEST(DataDir, APrefixWithoutShareLaylearnFallsBackToTheSourceTree) {
  Prefix p(false);
  EXPECT_EQ(resolve_data_dir(nullptr, p.root / "bin" / "laylearn", kSource), kSource);
}

TEST(DataDir, AProgramOutsideABinFolderReadsTheSourceTree) {
  Prefix p(true);
  // share/laylearn exists beside the program's folder, but the folder is not bin/.
  fs::create_directories(p.root / "build");
  EXPECT_EQ(resolve_data_dir(nullptr, p.root / "build" / "laylearn", kSource), kSource);
  EXPECT_EQ(resolve_data_dir(nullptr, fs::path(), kSource), kSource);
}

TEST(DataDir, ThisTestProgramIsKnownAndNotInstalled) {
  EXPECT_FALSE(executable_path().empty());
  if (std::getenv("LAYLEARN_DATA_DIR") == nullptr) {
    EXPECT_EQ(data_dir(), fs::path(LAYLEARN_SOURCE_DIR));
  }
}

}  // namespace
}  // namespace laylearn
