#include "core/output_directory.hpp"

#include <gtest/gtest.h>

#include <functional>
#include <string>

#include "../layered/run_fixture.hpp"
#include "core/errors.hpp"

namespace laylearn {
namespace {

class OutputDirectory : public testing::TempDirTest {};

// The message of the InputError `f` throws, or "" when it throws none.
std::string error_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST_F(OutputDirectory, ANewDirectoryOrAnEmptyOneIsAccepted) {
  EXPECT_EQ(error_of([&] { check_new_output_directory(dir_ / "a" / "b", "run", {}); }), "");
  EXPECT_EQ(error_of([&] { check_new_output_directory(dir_, "run", {dir_ / "config.yaml"}); }), "");
}

TEST_F(OutputDirectory, EachRefusalNamesTheDirectoryTheFlagAndWhatWasFound) {
  const auto file = write("a-file", "x");
  EXPECT_EQ(error_of([&] { check_new_output_directory(file / "run", "run", {}); }),
            file.string() + "/run: key '--out': expected a directory that can be made, found '" +
                file.string() + "' in its path, which is not a directory");
  EXPECT_EQ(error_of([&] { check_new_output_directory(file, "run", {}); }),
            file.string() +
                ": key '--out': expected a new or empty directory, found a file that is not a "
                "directory");
  EXPECT_EQ(error_of([&] { check_new_output_directory(dir_, "comparison", {dir_ / "plan"}); }),
            dir_.string() +
                ": key '--out': expected a new or empty directory, found a directory holding other "
                "files");
  write("plan", "");
  EXPECT_EQ(error_of([&] { check_new_output_directory(dir_, "comparison", {dir_ / "plan"}); }),
            dir_.string() +
                ": key '--out': expected a new or empty directory (add --resume to continue the "
                "comparison in it), found a directory that already holds a comparison");
}

TEST_F(OutputDirectory, AResumedDirectoryMustExistAndHoldItsMarker) {
  EXPECT_EQ(error_of([&] { check_resume_directory(dir_ / "none", "run", dir_ / "none" / "c"); }),
            (dir_ / "none").string() +
                ": key '--resume': expected a run directory to resume, found no such directory");
  EXPECT_EQ(error_of([&] { check_resume_directory(dir_, "stack run", dir_ / "experiment.yaml"); }),
            dir_.string() +
                ": key '--resume': expected a stack run directory to resume, found no "
                "experiment.yaml in it");
  write("experiment.yaml", "");
  EXPECT_EQ(error_of([&] { check_resume_directory(dir_, "stack run", dir_ / "experiment.yaml"); }),
            "");
}

}  // namespace
}  // namespace laylearn
