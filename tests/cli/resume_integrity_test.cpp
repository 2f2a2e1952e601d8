// The real program, killed with SIGKILL mid-run, its state files then corrupted one bit at a
// time: every `learn --resume` exits 2 or finishes exactly as the uninterrupted run (issue 25).
#include <gtest/gtest.h>

#include <algorithm>
#include <map>
#include <random>
#include <sstream>

#include "../layered/run_fixture.hpp"
#include "../layered/stack_fixture.hpp"
#include "run_program.hpp"

namespace laylearn {
namespace {

namespace fs = std::filesystem;

const char* kConfig = R"(layer: q
seed: 3
task: {name: noisy_quadratic, optimum: {x: 3, y: -2}, noise_sd: 1, trial_wall_ms: 2}
space:
  - {name: x, unit: mm, initial: 0, increment: 0.5, lower: -10, upper: 10}
  - {name: y, unit: deg, initial: 0, increment: 0.5, lower: -10, upper: 10}
learner: {name: policy_gradient, policies_per_iteration: 6, include_base: false}
trials_per_policy: 2
budget: {iterations: 10}
)";

std::vector<std::string> sorted_lines(const std::string& text) {
  std::vector<std::string> out;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) out.push_back(line);
  std::sort(out.begin(), out.end());
  return out;
}

class ResumeIntegrity : public testing::TempDirTest {
 protected:
  testing::Finished learn(const std::string& out, std::vector<std::string> extra = {}) {
    std::vector<std::string> args = {"learn", (dir_ / "c.yaml").string(), "--out",
                                     (dir_ / out).string()};
    args.insert(args.end(), extra.begin(), extra.end());
    return testing::run_program(args, (dir_ / ("log-" + out)).string());
  }
  bool same_as_whole(const std::string& out) {
    return read(dir_ / out / "iterations.jsonl") == read(dir_ / "whole/iterations.jsonl") &&
           read(dir_ / out / "result.yaml") == read(dir_ / "whole/result.yaml") &&
           sorted_lines(read(dir_ / out / "trials.jsonl")) ==
               sorted_lines(read(dir_ / "whole/trials.jsonl"));
  }
};

TEST_F(ResumeIntegrity, BitFlipsInAKilledRunAreRefusedWithStatusTwoOrChangeNothing) {
  write("c.yaml", kConfig);
  ASSERT_EQ(learn("whole").status, 0);
  ASSERT_EQ(testing::kill_after_lines({"learn", (dir_ / "c.yaml").string(), "--out",
                                       (dir_ / "killed").string(), "--robots", "2"},
                                      (dir_ / "log-killed").string(),
                                      dir_ / "killed/iterations.jsonl", 4)
                .status,
            -SIGKILL);
  std::map<std::string, std::string> state;
  for (const char* f :
       {"config.yaml", "checkpoint.json", "iterations.jsonl", "trials.jsonl", "timings.jsonl"})
    state[f] = read(dir_ / "killed" / f);

  std::mt19937_64 rng(6);
  int refused = 0, identical = 0;
  for (const auto& [file, good] : state) {
    for (int k = 0; k < 6; ++k) {
      fs::remove_all(dir_ / "r");
      fs::create_directories(dir_ / "r");
      for (const auto& [name, bytes] : state) write("r/" + name, bytes);
      std::string bad = good;
      const std::size_t bit = rng() % (bad.size() * 8);
      bad[bit / 8] = static_cast<char>(bad[bit / 8] ^ (1 << (bit % 8)));
      write("r/" + file, bad);
      const testing::Finished f = learn("r", {"--resume"});
      if (f.status == 2) {
        ++refused;
        EXPECT_EQ(f.err.rfind("laylearn: error: ", 0), 0u) << f.err;
        EXPECT_FALSE(fs::exists(dir_ / "r/result.yaml"));
      } else {
        EXPECT_EQ(f.status, 0) << file << " bit " << bit << ": " << f.err;
        EXPECT_TRUE(same_as_whole("r")) << file << " bit " << bit << ": a different run";
        ++identical;
      }
    }
  }
  EXPECT_GT(refused, 15) << identical << " identical";
}

TEST_F(ResumeIntegrity, AStackKilledInItsUpperLayerResumesExactlyAfterBeingMoved) {
  const std::string cfg = write("two.yaml", testing::two_layer_experiment(2)).string();
  auto run = [&](const std::string& out, std::vector<std::string> extra = {}) {
    std::vector<std::string> args = {"run", cfg, "--out", (dir_ / out).string()};
    args.insert(args.end(), extra.begin(), extra.end());
    return testing::run_program(args, (dir_ / ("log-" + out)).string());
  };
  ASSERT_EQ(run("whole").status, 0);
  ASSERT_EQ(testing::kill_after_lines({"run", cfg, "--out", (dir_ / "killed").string()},
                                      (dir_ / "log-killed").string(),
                                      dir_ / "killed/layers/top/iterations.jsonl", 3)
                .status,
            -SIGKILL);
  fs::rename(dir_ / "killed", dir_ / "moved");
  const testing::Finished f = run("moved", {"--resume"});
  ASSERT_EQ(f.status, 0) << f.err;
  EXPECT_NE(f.err.find("(the stack was moved or copied): config.yaml says so"), std::string::npos)
      << f.err;
  for (const char* file : {"manifest.json", "report.json", "layers/base/result.yaml",
                           "layers/top/result.yaml", "layers/top/iterations.jsonl"})
    EXPECT_EQ(read(dir_ / "moved" / file), read(dir_ / "whole" / file)) << file;
}

}  // namespace
}  // namespace laylearn
