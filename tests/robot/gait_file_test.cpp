#include "robot/gait_file.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "core/errors.hpp"

namespace laylearn {
namespace {

TEST(GaitFile, TheInitialGaitIsTheGaitSpacesInitialPolicy) {
  const GaitParams g = read_gait_file(initial_gait_path());
  EXPECT_EQ(g.to_policy(gait_space()), gait_space().initial());
  EXPECT_EQ(gait_space().size(), 12u);
}

std::string error_of(const std::string& text) {
  const auto path = std::filesystem::temp_directory_path() / "laylearn_gait_file_test.yaml";
  std::ofstream(path) << text;
  try {
    read_gait_file(path.string());
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(GaitFile, RefusesMissingUnknownAndOutOfBoundsParameters) {
  std::ifstream in(initial_gait_path());
  std::string initial((std::istreambuf_iterator<char>(in)), {});
  std::string missing = initial.substr(0, initial.find("  ground_fraction"));
  EXPECT_NE(error_of(missing).find("ground_fraction"), std::string::npos) << error_of(missing);
  EXPECT_NE(error_of(initial + "  wobble: 1\n").find("wobble"), std::string::npos);
  std::string far = initial;
  far.replace(far.find("locus_time: 0.5"), 15, "locus_time: 9");
  EXPECT_NE(error_of(far).find("locus_time"), std::string::npos) << error_of(far);
  EXPECT_NE(error_of(far).find("[0.25, 1.5]"), std::string::npos) << error_of(far);
}

}  // namespace
}  // namespace laylearn
