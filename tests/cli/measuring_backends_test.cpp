// Every command that measures goes through the backend the user chose (eval/measurement.hpp):
// `evaluate`, `acquisition evaluate`, `gait traverse`, `compare` and `reproduce` on the command
// backend (each robot a `laylearn robot serve` process) print and write byte for byte what they do
// on threads, and what cannot cross a process (a trace) is refused on it, with status 2.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "../layered/run_fixture.hpp"
#include "run_program.hpp"
#include "small_quadratic.hpp"
#include "tiny_reproduction.hpp"

namespace laylearn {
namespace {

using testing::configs;
using testing::Finished;
using testing::run_program;

// 60 trials of learning on a noisy quadratic (5 iterations of the policy gradient, 2 of random
// search); 4 final trials.
const std::string kQuadratic = testing::small_quadratic(5, "{trials: 60}", 4);

class MeasuringBackends : public testing::TempDirTest {
 protected:
  // Runs the command on threads and on the command backend (2 robots each); both must succeed.
  std::pair<Finished, Finished> both(const std::vector<std::string>& args, const std::string& name,
                                     bool with_out = false) {
    std::pair<Finished, Finished> r;
    for (const std::string backend : {"threads", "command"}) {
      std::vector<std::string> a = args;
      if (with_out) a.insert(a.end(), {"--out", (dir_ / (name + "-" + backend)).string()});
      a.insert(a.end(), {"--robots", "2", "--backend", backend});
      Finished f = run_program(a, (dir_ / ("log-" + name + "-" + backend)).string());
      EXPECT_EQ(f.status, 0) << name << " " << backend << ": " << f.err;
      (backend == std::string("threads") ? r.first : r.second) = std::move(f);
    }
    return r;
  }
  // `skip_lines`: the first lines may differ (a report's title names its directory).
  void expect_same_file(const std::string& name, const std::string& file, int skip_lines = 0) {
    const auto body = [&](const std::string& backend) {
      std::string text = read(dir_ / (name + "-" + backend) / file);
      for (int i = 0; i < skip_lines; ++i) text.erase(0, text.find('\n') + 1);
      return text;
    };
    const std::string threads = body("threads");
    EXPECT_FALSE(threads.empty()) << name << " " << file;
    EXPECT_EQ(body("command"), threads) << name << " " << file;
  }
};

TEST_F(MeasuringBackends, AcquisitionEvaluateAndGaitTraverseAreTheSameOnRobotProcesses) {
  const std::string gait = configs("gait-initial.yaml");
  const auto [t, c] = both({"acquisition", "evaluate", "--gait", gait, "--trials", "14", "--seed",
                            "4", "--json", "--trials-out", (dir_ / "trials.jsonl").string()},
                           "acquisition");
  EXPECT_NE(t.out.find("\"trials\":14"), std::string::npos) << t.out;
  EXPECT_EQ(c.out, t.out);
  // The command is code: the program says what it starts.
  EXPECT_NE(c.err.find("starting 2 robots (command backend), each with: /bin/sh -c"),
            std::string::npos)
      << c.err;

  const auto [gt, gc] =
      both({"gait", "traverse", "--gait", gait, "--traversals", "4", "--seed", "2", "--json"},
           "traverse");
  EXPECT_NE(gt.out.find("speed_mm_s_mean"), std::string::npos) << gt.out;
  EXPECT_EQ(gc.out, gt.out);
}

TEST_F(MeasuringBackends, EvaluateIsTheSameOnRobotProcesses) {
  const std::string quadratic = write("q.yaml", kQuadratic).string();
  const auto [t, c] = both({"evaluate", quadratic, "--trials", "9", "--seed", "3", "--json",
                            "--trials-out", (dir_ / "trials.jsonl").string()},
                           "evaluate");
  EXPECT_NE(t.out.find("\"trials\":9"), std::string::npos) << t.out;
  EXPECT_EQ(c.out, t.out);
}

// Not under the sanitize preset (CMakePresets.json): there it took 61 s, and the robot processes'
// code it runs is the code the tests above run; compare and reproduce run under the sanitizers in
// their own commands' tests.
TEST_F(MeasuringBackends, CompareAndReproduceAreTheSameOnRobotProcesses) {
  const std::string quadratic = write("q.yaml", kQuadratic).string();
  both({"compare", quadratic, "--learners", "policy_gradient,random_search", "--seeds", "2"},
       "compare", true);
  expect_same_file("compare", "comparison.json");
  expect_same_file("compare", "comparison.md");
  expect_same_file("compare", "runs/random_search/seed-2/iterations.jsonl");

  const std::string plan =
      write("plan.yaml", testing::tiny_plan(write("stack.yaml", testing::tiny_stack()).string()))
          .string();
  const auto [t, c] = both({"reproduce", "--plan", plan}, "reproduce", true);
  expect_same_file("reproduce", "evaluations.jsonl");
  expect_same_file("reproduce", "report.json");
  expect_same_file("reproduce", "report.md", 1);
  expect_same_file("reproduce", "layers/acquisition_A/iterations.jsonl");
  // The evaluations say how far they are and how long is left (11 trials in this plan).
  EXPECT_NE(t.err.find("; 11/11 trials of the evaluations, ETA "), std::string::npos) << t.err;
  // The traced evaluation cannot come from a robot process: it ran here, and the run said so.
  expect_same_file("reproduce", "layers/acquisition_A/traces.jsonl");
  EXPECT_NE(c.err.find("traced in this process (simulated robots): a command robot keeps no "
                       "trace it could send"),
            std::string::npos)
      << c.err;
}

TEST_F(MeasuringBackends, WhatCannotCrossAProcessIsRefusedWithStatusTwo) {
  const std::string gait = configs("gait-initial.yaml");
  const auto expect_refused = [&](const std::vector<std::string>& args, const std::string& says) {
    const Finished f = run_program(args, (dir_ / "log-refused").string());
    EXPECT_EQ(f.status, 2) << f.err;
    EXPECT_NE(f.err.find(says), std::string::npos) << f.err;
  };
  expect_refused({"acquisition", "evaluate", "--gait", gait, "--trials", "1", "--trace",
                  (dir_ / "t.jsonl").string(), "--backend", "command"},
                 "--trace");
  expect_refused({"gait", "traverse", "--gait", gait, "--trace", (dir_ / "t.jsonl").string(),
                  "--backend", "command"},
                 "the threads backend");
  expect_refused({"gait", "traverse", "--gait", gait, "--robot-tries", "3"},
                 "the command backend (--backend command)");
  expect_refused({"acquisition", "evaluate", "--gait", gait, "--trials", "1", "--backend", "ssh"},
                 "one of the backends {threads, command, mpi}");
  // Without mpirun there are no MPI ranks to measure on.
  expect_refused({"gait", "traverse", "--gait", gait, "--backend", "mpi"},
                 "a program not started by mpirun");
  EXPECT_FALSE(std::filesystem::exists(dir_ / "t.jsonl"));
}

}  // namespace
}  // namespace laylearn
