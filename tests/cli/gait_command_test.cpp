// The gait commands on the real program: their JSON, and bad gait files refused with status 2.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "../layered/run_fixture.hpp"
#include "run_program.hpp"

namespace laylearn::testing {
namespace {

class GaitCommand : public TempDirTest {};

const std::string kInitial = std::string(LAYLEARN_SOURCE_DIR) + "/configs/gait-initial.yaml";

TEST_F(GaitCommand, WalkPrintsSpeedFallDriftAndHeading) {
  const Finished f = run_program({"gait", "walk", "--gait", kInitial, "--seconds", "4", "--seed", "2", "--json"},
                                 (dir_ / "walk").string());
  ASSERT_EQ(f.status, 0) << f.err;
  const auto j = nlohmann::json::parse(f.out);
  EXPECT_FALSE(j.at("fell").get<bool>());
  EXPECT_GT(j.at("speed_mm_s").get<double>(), 150.0);
  EXPECT_TRUE(j.contains("lateral_drift_mm"));
  EXPECT_TRUE(j.contains("heading_change_deg"));
}

TEST_F(GaitCommand, TraverseIsTheSameWithOneOrTwoRobots) {
  const std::vector<std::string> args = {"gait", "traverse", "--gait", kInitial, "--traversals", "4", "--seed", "3", "--json"};
  auto one = args, two = args;
  one.insert(one.end(), {"--robots", "1"});
  two.insert(two.end(), {"--robots", "2"});
  const Finished a = run_program(one, (dir_ / "one").string());
  const Finished b = run_program(two, (dir_ / "two").string());
  ASSERT_EQ(a.status, 0) << a.err;
  EXPECT_EQ(a.out, b.out);
  const auto j = nlohmann::json::parse(a.out);
  EXPECT_EQ(j.at("speeds_mm_s").size(), 4u);
  EXPECT_EQ(j.at("falls").get<int>(), 0);
  EXPECT_GT(j.at("robot_seconds").get<double>(), 4 * 1600.0 / 350.0);
}

// Every command's --seed has the range of a config's seed (cli/shared_options.hpp): the gait and
// robot commands once took any text CLI11 could wrap into a std::uint64_t ("-1").
TEST_F(GaitCommand, EveryCommandsSeedIsRefusedOutsideTheConfigsRange) {
  const std::vector<std::vector<std::string>> commands = {
      {"gait", "walk", "--gait", kInitial, "--seconds", "1"},
      {"gait", "traverse", "--gait", kInitial, "--traversals", "1"},
      {"acquisition", "evaluate", "--gait", kInitial, "--trials", "1"},
      {"robot", "stand", "--seconds", "1"}};
  for (const auto& command : commands) {
    for (const char* seed : {"-1", "18446744073709551615"}) {
      auto args = command;
      args.insert(args.end(), {"--seed", seed});
      const Finished f = run_program(args, (dir_ / "seed").string());
      EXPECT_EQ(f.status, 2) << command[0] << " " << command[1] << " --seed " << seed << ": "
                             << f.err;
      EXPECT_NE(f.err.find("expected a whole number from 0 to 9223372036854775807"),
                std::string::npos)
          << command[0] << " " << command[1] << ": " << f.err;
    }
  }
}

TEST_F(GaitCommand, RefusesBadGaitFilesWithStatusTwo) {
  const std::string text = read(kInitial);
  struct Case {
    std::string name, text, message;
  };
  std::string far = text;
  far.replace(far.find("locus_time: 0.5"), 15, "locus_time: 3");
  const std::vector<Case> cases = {
      {"missing", text.substr(0, text.find("  ground_fraction")), "ground_fraction"},
      {"unknown", text + "  tail_wag: 1\n", "tail_wag"},
      {"outside", far, "within [0.25, 1.5]"},
      {"not yaml", "policy: [1, 2", "YAML"},
  };
  for (const auto& c : cases) {
    const auto path = write(c.name + ".yaml", c.text);
    for (const char* sub : {"walk", "traverse"}) {
      const Finished f = run_program({"gait", sub, "--gait", path.string(), "--json"}, (dir_ / c.name).string());
      EXPECT_EQ(f.status, 2) << c.name << " " << sub;
      EXPECT_NE(f.err.find(c.message), std::string::npos) << c.name << ": " << f.err;
      EXPECT_NE(f.err.find(path.string()), std::string::npos) << c.name << ": " << f.err;
    }
  }
  const Finished none = run_program({"gait", "walk", "--gait", (dir_ / "nope.yaml").string()}, (dir_ / "nope").string());
  EXPECT_EQ(none.status, 2);
}

}  // namespace
}  // namespace laylearn::testing
