// The evaluator backends end to end through the real program: threads, command (robots are
// `laylearn robot serve` processes, the Python driver skeleton, or misbehaving robots) and mpi
// give byte-identical iterations.jsonl; faults cost retries, or stop the run cleanly.
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <cstdlib>
#include <sstream>

#include "../layered/run_fixture.hpp"
#include "run_program.hpp"
#include "small_quadratic.hpp"

namespace laylearn {
namespace {

using testing::Finished;
using testing::run_program;

const std::string kSource = LAYLEARN_SOURCE_DIR;
const std::string kBinary = LAYLEARN_BINARY;
const std::string kMisbehaving = kSource + "/tests/eval/data/misbehaving_robot.py";
const std::string kDriver = kSource + "/scripts/physical_robot_driver.py";

// 5 iterations x 6 policies x 2 trials; the final evaluation adds 2.
const std::string kQuadratic = testing::small_quadratic(3, "{iterations: 5}");

const char* kBernoulli = R"(seed: 11
task: {name: bernoulli, optimum: {a: 1.5, b: -0.5}, width: {a: 2, b: 3}, p_min: 0.05, p_max: 0.95}
space:
  - {name: a, initial: 0, increment: 0.5, lower: -5, upper: 5}
  - {name: b, initial: 0, increment: 0.5, lower: -5, upper: 5}
learner: {name: policy_gradient, policies_per_iteration: 4}
trials_per_policy: 3
budget: {iterations: 4}
)";

std::vector<std::string> sorted_lines(const std::string& text) {
  std::vector<std::string> out;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) out.push_back(line);
  std::sort(out.begin(), out.end());
  return out;
}

std::size_t count_lines(const std::string& text) {
  return static_cast<std::size_t>(std::count(text.begin(), text.end(), '\n'));
}

// Runs any program (found on PATH) with stdout/stderr to `stem`.out/.err.
Finished run_any(const std::vector<std::string>& args, const std::string& stem) {
  const pid_t pid = ::fork();
  if (pid == 0) {
    const int out = ::open((stem + ".out").c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    const int err = ::open((stem + ".err").c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    ::dup2(out, 1);
    ::dup2(err, 2);
    std::vector<std::string> copy = args;
    std::vector<char*> argv;
    for (auto& a : copy) argv.push_back(a.data());
    argv.push_back(nullptr);
    ::execvp(argv[0], argv.data());
    ::_exit(127);
  }
  return testing::wait_program(pid, stem);
}

class Backends : public testing::TempDirTest {
 protected:
  Finished learn(const std::string& config, const std::string& out,
                 const std::vector<std::string>& extra) {
    std::vector<std::string> args = {"learn", config, "--out", (dir_ / out).string()};
    args.insert(args.end(), extra.begin(), extra.end());
    return run_program(args, (dir_ / ("log-" + out)).string());
  }
  // A misbehaving robot (tests/eval/data/misbehaving_robot.py) with its own shared state.
  std::string misbehaving(const std::string& mode, int on, int times = 1) {
    const auto state = dir_ / ("state-" + mode + std::to_string(on) + "x" + std::to_string(times));
    std::filesystem::create_directories(state);
    return "python3 " + kMisbehaving + " " + mode + " " + kBinary + " " + state.string() + " " +
           std::to_string(on) + " " + std::to_string(times) + " 1";
  }
  void expect_same_run(const std::string& a, const std::string& b) {
    const std::string it = read(dir_ / a / "iterations.jsonl");
    ASSERT_EQ(count_lines(it), 5u);
    EXPECT_EQ(read(dir_ / b / "iterations.jsonl"), it) << b;
    EXPECT_EQ(read(dir_ / b / "result.yaml"), read(dir_ / a / "result.yaml")) << b;
    // Every trial logged exactly once: the same lines, whatever order robots finished in.
    const auto trials = sorted_lines(read(dir_ / a / "trials.jsonl"));
    EXPECT_EQ(trials.size(), 5u * 6 * 2 + 2);
    EXPECT_EQ(sorted_lines(read(dir_ / b / "trials.jsonl")), trials) << b;
  }
};

TEST_F(Backends, ThreadsCommandAndMpiGiveByteIdenticalIterationLogs) {
  const auto cfg = write("q.yaml", kQuadratic).string();
  ASSERT_EQ(learn(cfg, "threads", {"--robots", "2"}).status, 0);
  const Finished c = learn(cfg, "command", {"--robots", "2", "--backend", "command"});
  ASSERT_EQ(c.status, 0) << c.err;
  expect_same_run("threads", "command");
  EXPECT_NE(read(dir_ / "command/config.yaml").find("robot serve"), std::string::npos);
  // The command is code: learn says what it is about to run.
  EXPECT_NE(c.err.find("starting 2 robots (command backend), each with: /bin/sh -c '" + kBinary +
                       "' robot serve\n"),
            std::string::npos)
      << c.err;

  // mpirun as root (CI) needs its permission; the sanitizer's leak check would count
  // OpenMPI's own allocations, so it is off for this run only.
  ::setenv("OMPI_ALLOW_RUN_AS_ROOT", "1", 1);
  ::setenv("OMPI_ALLOW_RUN_AS_ROOT_CONFIRM", "1", 1);
  ::setenv("ASAN_OPTIONS", "detect_leaks=0", 1);
  const Finished m = run_any({"mpirun", "-np", "3", "--oversubscribe", kBinary, "learn", cfg,
                              "--out", (dir_ / "mpi").string(), "--backend", "mpi"},
                             (dir_ / "log-mpi").string());
  ASSERT_EQ(m.status, 0) << m.err << m.out;
  expect_same_run("threads", "mpi");
}

TEST_F(Backends, ThePythonDriverSkeletonServesTheBenchmarkTasksBitForBit) {
  for (const std::string& text : {kQuadratic, std::string(kBernoulli)}) {
    const std::string name = text == kQuadratic ? "q" : "b";
    const auto cfg = write(name + ".yaml", text).string();
    ASSERT_EQ(learn(cfg, name + "-threads", {}).status, 0);
    const Finished p = learn(cfg, name + "-python",
                             {"--backend", "command", "--robots", "2", "--robot-command",
                              "python3 " + kDriver + " --name aibo"});
    ASSERT_EQ(p.status, 0) << p.err;
    const std::string it = read(dir_ / (name + "-threads") / "iterations.jsonl");
    EXPECT_GT(it.size(), 1000u);
    EXPECT_EQ(read(dir_ / (name + "-python") / "iterations.jsonl"), it) << name;
  }
}

TEST_F(Backends, RobotsThatCrashHangBabbleOrGoAwayCostOnlyARetry) {
  const auto cfg = write("q.yaml", kQuadratic).string();
  ASSERT_EQ(learn(cfg, "clean", {}).status, 0);
  struct Case {
    std::string mode, expected;
  };
  for (const Case& c : {Case{"crash",
                             "('misbehaving-crash') exited during an evaluation (exit "
                             "status 3, after 1 of 2 trials)"},
                        Case{"hang", "did not finish an evaluation within 1.5 s"},
                        Case{"garbage", "sent a malformed line (not JSON): 'the robot's cat"},
                        Case{"away", "('misbehaving-away') exited during an evaluation"}}) {
    // Two robots, so the other one goes on while the faulty one is restarted.
    const Finished f = learn(cfg, c.mode,
                             {"--backend", "command", "--robots", "2", "--robot-time-limit", "1.5",
                              "--robot-command", misbehaving(c.mode, 3)});
    ASSERT_EQ(f.status, 0) << c.mode << ": " << f.err;
    EXPECT_NE(f.err.find(c.expected), std::string::npos) << f.err;
    EXPECT_NE(f.err.find("starting it again to rerun its evaluation (try 2 of 3)"),
              std::string::npos)
        << f.err;
    expect_same_run("clean", c.mode);
  }
}

TEST_F(Backends, ImpossibleRobotRepliesAreRefusedAndRetriedLikeFaults) {
  const auto quadratic = write("q.yaml", kQuadratic).string();
  const auto bernoulli = write("b.yaml", kBernoulli).string();
  ASSERT_EQ(learn(quadratic, "clean-q", {}).status, 0);
  ASSERT_EQ(learn(bernoulli, "clean-b", {}).status, 0);
  struct Case {
    std::string mode, config, clean, expected;
  };
  const std::string q = quadratic, b = bernoulli;
  for (const Case& c :
       {Case{"negative", q, "clean-q",
             "sent a malformed line ('robot_seconds' is not a robot time from 0 to 1e6 s): "
             "'{\"detail\":{},\"id\":"},
        Case{"overflow", q, "clean-q", "sent a malformed line (not JSON): '{\"detail\":{}"},
        Case{"index", q, "clean-q", "sent trial 5 where trial 0 of 2 was due"},
        Case{"extra", q, "clean-q", "sent trial 2 where trial 2 of 2 was due"},
        Case{"range", b, "clean-b",
             "sent trial 0 with the value 7, outside the range of bernoulli's trial values [0, "
             "1]: '{"}}) {
    const Finished f = learn(c.config, c.mode,
                             {"--backend", "command", "--robots", "2", "--robot-command",
                              misbehaving(c.mode, 3)});
    ASSERT_EQ(f.status, 0) << c.mode << ": " << f.err;
    EXPECT_NE(f.err.find(c.expected), std::string::npos) << c.mode << ": " << f.err;
    EXPECT_NE(f.err.find("starting it again to rerun its evaluation (try 2 of 3)"),
              std::string::npos)
        << f.err;
    // The bad reply left no trace: the run is the clean one, byte for byte.
    const std::string it = read(dir_ / c.clean / "iterations.jsonl");
    EXPECT_GT(count_lines(it), 3u);
    EXPECT_EQ(read(dir_ / c.mode / "iterations.jsonl"), it) << c.mode;
    EXPECT_EQ(read(dir_ / c.mode / "result.yaml"), read(dir_ / c.clean / "result.yaml")) << c.mode;
    EXPECT_EQ(sorted_lines(read(dir_ / c.mode / "trials.jsonl")),
              sorted_lines(read(dir_ / c.clean / "trials.jsonl")))
        << c.mode;
  }
}

TEST_F(Backends, ARobotThatKeepsFailingStopsTheRunCleanlyAndItResumesExactly) {
  const auto cfg = write("q.yaml", kQuadratic).string();
  ASSERT_EQ(learn(cfg, "clean", {}).status, 0);
  // From the 20th evaluation on (iteration 4 of 5), every evaluation hangs.
  const Finished f = learn(cfg, "broken",
                           {"--backend", "command", "--robot-time-limit", "1", "--robot-tries", "2",
                            "--robot-command", misbehaving("hang", 20, 1000)});
  EXPECT_EQ(f.status, 1) << f.err;
  EXPECT_NE(f.err.find("laylearn: failed: robot 1 ('misbehaving-hang') (command: python3 "),
            std::string::npos)
      << f.err;
  EXPECT_NE(f.err.find("failed one evaluation 2 times; try 1: did not finish an evaluation "
                       "within 1 s (after 0 of 2 trials); try 2: did not finish"),
            std::string::npos)
      << f.err;
  EXPECT_NE(f.err.find("The run stopped in iteration 4; its checkpoint holds the 3 complete "
                       "iterations (continue with --resume)"),
            std::string::npos)
      << f.err;
  const std::string checkpoint = read(dir_ / "broken/checkpoint.json");
  EXPECT_NE(checkpoint.find("\"iterations\": 3,"), std::string::npos) << checkpoint;
  EXPECT_EQ(count_lines(read(dir_ / "broken/iterations.jsonl")), 3u);
  EXPECT_FALSE(std::filesystem::exists(dir_ / "broken/result.yaml"));

  // The robot is mended: the run resumes where it stopped and ends as the clean run did.
  const Finished r = learn(cfg, "broken", {"--resume", "--backend", "command"});
  ASSERT_EQ(r.status, 0) << r.err;
  expect_same_run("clean", "broken");
}

TEST_F(Backends, ARobotThatCannotRunTheTaskStopsTheRunBeforeItStarts) {
  const auto cfg = write("q.yaml", kQuadratic).string();
  const Finished f = learn(
      cfg, "out",
      {"--backend", "command", "--robot-command",
       R"(echo '{"type":"hello","protocol":1,"robot":"toaster","tasks":["bernoulli"]}'; cat)"});
  EXPECT_EQ(f.status, 1) << f.err;
  EXPECT_NE(f.err.find("robot 1 ('toaster') (command: echo "), std::string::npos) << f.err;
  EXPECT_NE(f.err.find("cannot run task 'noisy_quadratic'; it runs: bernoulli"), std::string::npos)
      << f.err;
  EXPECT_FALSE(std::filesystem::exists(dir_ / "out"));
}

TEST_F(Backends, BadBackendSettingsAreBadInput) {
  const auto cfg = write("q.yaml", kQuadratic).string();
  Finished f = learn(cfg, "a", {"--backend", "carrier-pigeon"});
  EXPECT_EQ(f.status, 2);
  EXPECT_NE(
      f.err.find("key '--backend': expected one of the backends {threads, command, mpi}, found "
                 "'carrier-pigeon'"),
      std::string::npos)
      << f.err;
  f = learn(cfg, "b", {"--robot-command", "true"});
  EXPECT_EQ(f.status, 2);
  EXPECT_NE(f.err.find("expected the command backend (--backend command), found the threads"),
            std::string::npos)
      << f.err;
  const auto bad =
      write("bad.yaml", std::string(kQuadratic) + "backend: {name: command, tries: 0}\n");
  f = learn(bad.string(), "c", {});
  EXPECT_EQ(f.status, 2);
  EXPECT_NE(f.err.find("backend.tries"), std::string::npos) << f.err;
  f = learn(cfg, "d", {"--backend", "mpi"});
  EXPECT_EQ(f.status, 2);
  EXPECT_NE(f.err.find("mpi under mpirun with at least 2 ranks"), std::string::npos) << f.err;
  EXPECT_FALSE(std::filesystem::exists(dir_ / "d"));
}

}  // namespace
}  // namespace laylearn
