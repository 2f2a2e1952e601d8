// The `laylearn robot` commands, run as a user would (LAYLEARN_BINARY).
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <nlohmann/json.hpp>

#include <array>
#include <cstdio>
#include <string>

namespace {

struct CliRun {
  int status;
  std::string out;
};

// Runs `stdin_text | laylearn args` through the shell; stderr is kept apart from the JSON.
CliRun run(const std::string& args, const std::string& stdin_text = "") {
  const std::string cmd =
      "printf '%s' '" + stdin_text + "' | " LAYLEARN_BINARY " " + args + " 2>/dev/null";
  FILE* p = popen(cmd.c_str(), "r");
  if (p == nullptr) return {-1, ""};
  std::string out;
  std::array<char, 4096> buf;
  while (const std::size_t n = fread(buf.data(), 1, buf.size(), p)) out.append(buf.data(), n);
  const int st = pclose(p);
  return {WIFEXITED(st) ? WEXITSTATUS(st) : -1, out};
}

TEST(RobotCli, InfoListsTheSixteenJointsAndTheMass) {
  const CliRun r = run("robot info --json");
  ASSERT_EQ(r.status, 0);
  const auto j = nlohmann::json::parse(r.out);
  ASSERT_EQ(j["joints"].size(), 16u);
  EXPECT_EQ(j["joints"][0]["name"], "LF_rotator");
  EXPECT_EQ(j["joints"][0]["lower_deg"], -115);
  EXPECT_EQ(j["joints"][12]["name"], "neck_tilt");
  EXPECT_EQ(j["joints"][15]["upper_deg"], -3);
  EXPECT_NEAR(j["total_mass_kg"].template get<double>(), 1.612, 1e-9);
}

TEST(RobotCli, FkReportsFeetAndCameraInTheBodyFrame) {
  const CliRun zero = run("robot fk --json", "{}");
  ASSERT_EQ(zero.status, 0);
  const auto z = nlohmann::json::parse(zero.out);
  EXPECT_NEAR(z["feet_mm"]["LF"][0].template get<double>(), 68.97, 0.01);
  EXPECT_NEAR(z["feet_mm"]["RH"][1].template get<double>(), -67.2, 0.01);
  EXPECT_NEAR(z["feet_mm"]["LH"][2].template get<double>(), -135.78, 0.01);
  EXPECT_NEAR(z["camera_mm"][0].template get<double>(), 148.56, 0.01);
  EXPECT_NEAR(z["camera_mm"][2].template get<double>(), 84.9, 0.01);
  // Pan +60: the camera swings left about the pan axis through tilt1 (x = 67.5), 81.06 mm
  // out: (67.5 + 81.06 cos 60, 81.06 sin 60) = (108.03, 70.20).
  const auto p = nlohmann::json::parse(run("robot fk --json", "{\"neck_pan\": 60}").out);
  EXPECT_NEAR(p["camera_mm"][0].template get<double>(), 108.03, 0.01);
  EXPECT_NEAR(p["camera_mm"][1].template get<double>(), 70.20, 0.01);
  // Only the named joint moves: LF rotator +90 leaves the other feet where they were.
  const auto l = nlohmann::json::parse(run("robot fk --json", "{\"LF_rotator\": 90}").out);
  EXPECT_NEAR(l["feet_mm"]["LF"][0].template get<double>(), 199.74, 0.01);
  EXPECT_EQ(l["feet_mm"]["RF"], z["feet_mm"]["RF"]);
}

TEST(RobotCli, BadFkInputExitsWithStatusTwo) {
  EXPECT_EQ(run("robot fk --json", "{\"LF_rotatr\": 1}").status, 2);    // unknown joint
  EXPECT_EQ(run("robot fk --json", "{\"LF_knee\": 130}").status, 2);    // beyond 122
  EXPECT_EQ(run("robot fk --json", "{\"mouth\": 0}").status, 2);        // range -55..-3
  EXPECT_EQ(run("robot fk --json", "{\"LF_knee\": \"a\"}").status, 2);  // not a number
  EXPECT_EQ(run("robot fk --json", "{\"LF_knee\": ").status, 2);        // malformed
  EXPECT_EQ(run("robot fk --json", "[1, 2]").status, 2);                // not an object
  EXPECT_EQ(run("robot fk --json --scene /nonexistent.xml", "{}").status, 2);
}

TEST(RobotCli, StandReportsAStableStanceAndIsDeterministicPerSeed) {
  const CliRun a = run("robot stand --seconds 2 --seed 4 --json");
  ASSERT_EQ(a.status, 0);
  const auto j = nlohmann::json::parse(a.out);
  EXPECT_EQ(j["fell"], false);
  EXPECT_EQ(j["warnings"], 0);
  const double lo = j["torso_height_mm_min"], hi = j["torso_height_mm_max"];
  EXPECT_LT(hi - lo, 3.0);
  EXPECT_NEAR(0.5 * (lo + hi), 125.0, 5.0);
  EXPECT_EQ(run("robot stand --seconds 2 --seed 4 --json").out, a.out);  // same seed, same trial
  EXPECT_NE(run("robot stand --seconds 2 --seed 5 --json").out, a.out);  // another seed, another
  EXPECT_EQ(run("robot stand --seconds -1 --json").status, 2);
  EXPECT_EQ(run("robot stand --seconds abc --json").status, 2);
}

}  // namespace
