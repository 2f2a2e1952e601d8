#include <gtest/gtest.h>

#include <algorithm>
#include <sstream>

#include "../layered/run_fixture.hpp"
#include "run_program.hpp"

namespace laylearn {
namespace {

using testing::run_program;

const char* kConfig = R"(layer: q
seed: 3
task: {name: noisy_quadratic, optimum: {x: 3, y: -2}, noise_sd: 1, trial_wall_ms: TRIAL_MS}
space:
  - {name: x, unit: mm, initial: 0, increment: 0.5, lower: -10, upper: 10}
  - {name: y, unit: deg, initial: 0, increment: 0.5, lower: -10, upper: 10}
learner: {name: policy_gradient, policies_per_iteration: 6, include_base: false}
trials_per_policy: 2
budget: {iterations: 12}
)";

std::string config_with(int trial_ms) {
  std::string c = kConfig;
  c.replace(c.find("TRIAL_MS"), 8, std::to_string(trial_ms));
  return c;
}

std::vector<std::string> sorted_lines(const std::string& text) {
  std::vector<std::string> out;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) out.push_back(line);
  std::sort(out.begin(), out.end());
  return out;
}

class LearnCommand : public testing::TempDirTest {
 protected:
  testing::Finished learn(const std::vector<std::string>& extra, const std::string& config,
                          const std::string& out) {
    std::vector<std::string> args = {"learn", config, "--out", (dir_ / out).string()};
    args.insert(args.end(), extra.begin(), extra.end());
    return run_program(args, (dir_ / ("log-" + out)).string());
  }
};

TEST_F(LearnCommand, HelpSaysAConfigNamingACommandIsCode) {
  const auto f = run_program({"learn", "--help"}, (dir_ / "help").string());
  ASSERT_EQ(f.status, 0) << f.err;
  EXPECT_NE(f.out.find("A config naming backend.command is code: learn runs that command through "
                       "/bin/sh"),
            std::string::npos)
      << f.out;
  EXPECT_NE(f.out.find("run through /bin/sh -c as code"), std::string::npos) << f.out;
}

TEST_F(LearnCommand, RunsShowingProgressAndASummaryNamingTheResult) {
  const auto cfg = write("c.yaml", config_with(0)).string();
  const auto f = learn({}, cfg, "out");
  ASSERT_EQ(f.status, 0) << f.err;
  EXPECT_NE(f.err.find("iteration 1/12: base score "), std::string::npos) << f.err;
  // Trials done of planned (12 iterations of 12, the final evaluation's 2 apart), and an ETA
  // from this run's wall time per trial.
  EXPECT_NE(f.err.find(", trials 12/144 (+2 final), robot time 12.0 s, elapsed "),
            std::string::npos)
      << f.err;
  EXPECT_NE(f.err.find(" s, ETA "), std::string::npos) << f.err;
  EXPECT_NE(f.err.find("iteration 12/12"), std::string::npos) << f.err;
  EXPECT_EQ(f.out.rfind("learned in 12 iterations, 146 trials, 146 s of robot time: score ", 0), 0u)
      << f.out;
  EXPECT_NE(f.out.find("-> " + (dir_ / "out/result.yaml").string() + "\n"), std::string::npos)
      << f.out;
}

TEST_F(LearnCommand, OneAndTwoRobotsGiveByteIdenticalLogsAndResults) {
  const auto cfg = write("c.yaml", config_with(1)).string();
  ASSERT_EQ(learn({"--robots", "1"}, cfg, "r1").status, 0);
  ASSERT_EQ(learn({"--robots", "2"}, cfg, "r2").status, 0);
  const std::string one = read(dir_ / "r1/iterations.jsonl");
  EXPECT_GT(one.size(), 1000u);
  EXPECT_EQ(read(dir_ / "r2/iterations.jsonl"), one);
  EXPECT_EQ(read(dir_ / "r2/result.yaml"), read(dir_ / "r1/result.yaml"));
  // --seed changes the run.
  ASSERT_EQ(learn({"--seed", "4"}, cfg, "s4").status, 0);
  EXPECT_NE(read(dir_ / "s4/iterations.jsonl"), one);
}

TEST_F(LearnCommand, AKilledRunResumesToByteIdenticalLogsAndResult) {
  // 12 iterations x 12 trials x 3 ms: about half a second; the kill lands after 3 to 8 iterations.
  const auto cfg = write("c.yaml", config_with(3)).string();
  ASSERT_EQ(learn({}, cfg, "whole").status, 0);
  for (int stop_after : {3, 7}) {
    const std::string out = "killed" + std::to_string(stop_after);
    const auto killed = testing::kill_after_lines(
        {"learn", cfg, "--out", (dir_ / out).string(), "--robots", "2"},
        (dir_ / ("log-" + out)).string(), dir_ / out / "iterations.jsonl",
        static_cast<std::size_t>(stop_after));
    ASSERT_EQ(killed.status, -SIGKILL) << "the run finished before the kill";
    ASSERT_FALSE(std::filesystem::exists(dir_ / out / "result.yaml"));
    const auto resumed = learn({"--resume"}, cfg, out);
    ASSERT_EQ(resumed.status, 0) << resumed.err;
    EXPECT_EQ(read(dir_ / out / "iterations.jsonl"), read(dir_ / "whole/iterations.jsonl"))
        << stop_after;
    EXPECT_EQ(read(dir_ / out / "result.yaml"), read(dir_ / "whole/result.yaml")) << stop_after;
    // Every trial is logged exactly once, the killed iteration's included (two robots log in
    // finishing order, so compare the sorted lines).
    EXPECT_EQ(sorted_lines(read(dir_ / out / "trials.jsonl")),
              sorted_lines(read(dir_ / "whole/trials.jsonl")));
  }
}

// The example configs the docs point to, run as shipped: each learns what its comment promises.
TEST_F(LearnCommand, TheShippedConfigsLearn) {
  const std::string root = LAYLEARN_SOURCE_DIR;
  auto f = learn({}, root + "/configs/quadratic.yaml", "quadratic");
  ASSERT_EQ(f.status, 0) << f.err;
  const std::string q = read(dir_ / "quadratic/result.yaml");
  // The base ends near (3, -2, 5): score (minus the squared distance) above -1.5.
  const double q_score = std::stod(q.substr(q.find("\nscore: ") + 8));
  EXPECT_GT(q_score, -1.5) << q;
  f = learn({}, root + "/configs/bernoulli.yaml", "bernoulli");
  ASSERT_EQ(f.status, 0) << f.err;
  const std::string b = read(dir_ / "bernoulli/result.yaml");
  // From about 27% success to over 45% (100 final trials).
  EXPECT_GT(std::stod(b.substr(b.find("\nscore: ") + 8)), 0.45) << b;
  EXPECT_NE(b.find("\ntrials: 2020\n"), std::string::npos) << b;  // 20 x 8 x 12 + 100
  EXPECT_NE(b.find("\n  slowdown_factor: 1\n"), std::string::npos)
      << b;  // as in every run of the paper
}

struct BadInput {
  const char* what;
  std::string config;                 // the config's text; "" = no file at all
  std::vector<std::string> messages;  // parts the message must contain
};

TEST_F(LearnCommand, RefusesBadInputWithStatusTwoAMessageAndNoOutputDirectory) {
  const std::string good = config_with(0);
  auto replace = [&](const std::string& from, const std::string& to) {
    std::string c = good;
    c.replace(c.find(from), from.size(), to);
    return c;
  };
  std::string space_file_config = good;
  space_file_config.replace(space_file_config.find("space:"),
                            space_file_config.find("learner:") - space_file_config.find("space:"),
                            "space_file: nowhere.yaml\n");
  const std::vector<BadInput> cases = {
      {"missing file",
       "",
       {"c.yaml: expected a readable file, found no such file or no permission"}},
      {"empty file", "\n", {"c.yaml: expected a YAML document, found nothing"}},
      {"not YAML", "layer: [q\nseed: {", {"c.yaml:", "expected valid YAML, found a syntax error"}},
      {"truncated",
       good.substr(0, good.find("  - {name: y") + 20),
       {"c.yaml:6:", "expected valid YAML, found a syntax error"}},
      {"not a map", "- 1\n- 2\n", {"c.yaml:1: expected a map of keys to values, found a list"}},
      {"wrong type",
       replace("trials_per_policy: 2", "trials_per_policy: two"),
       {"c.yaml:8: key 'trials_per_policy': expected a whole number, found 'two'"}},
      {"non-finite",
       replace("initial: 0, increment: 0.5, lower: -10, upper: 10}\n  - {name: y",
               "initial: .nan, increment: 0.5, lower: -10, upper: 10}\n  - {name: y"),
       {"c.yaml:5: key 'space[0].initial': expected a finite number, found '.nan'"}},
      {"eps zero",
       replace("increment: 0.5, lower: -10, upper: 10}\n  - {name: y",
               "increment: 0, lower: -10, upper: 10}\n  - {name: y"),
       {"c.yaml:5: key 'space[0].increment': expected a number > 0, found '0'"}},
      {"eps negative",
       replace("deg, initial: 0, increment: 0.5", "deg, initial: 0, increment: -0.5"),
       {"c.yaml:6: key 'space[1].increment': expected a number > 0, found '-0.5'"}},
      {"initial outside bounds",
       replace("deg, initial: 0", "deg, initial: 11"),
       {"c.yaml:6: key 'space[1].initial': expected a number within [-10, 10], found '11'"}},
      {"duplicate name",
       replace("{name: y", "{name: x"),
       {"c.yaml:6: key 'space[1].name': expected a name not used before, found 'x' again"}},
      {"unknown key",
       replace("trials_per_policy: 2", "trials_per_policy: 2\niterations: 5"),
       {"c.yaml:9: key 'iterations': expected one of the keys {layer, seed, robots, backend, task, "
        "space, space_file, "
        "learner, trials_per_policy, budget, final_trials}, found the unknown key 'iterations'"}},
      {"unknown learner key",
       replace("include_base: false", "include_base: false, eta: 2"),
       {"c.yaml:7: key 'learner.eta': expected one of the keys"}},
      {"unknown task key",
       replace("noise_sd: 1", "noise_sd: 1, noise: 2"),
       {"c.yaml:3: key 'task.noise': expected"}},
      {"missing budget",
       replace("budget: {iterations: 12}", "budget: {}"),
       {"c.yaml:9: key 'budget': expected a map with 'iterations', 'trials' or both, found "
        "neither"}},
      {"missing space file",
       space_file_config,
       {"c.yaml:4: key 'space_file': expected an existing parameter space file (relative to the "
        "config), found '",
        "nowhere.yaml', which does not exist"}},
      {"space and space_file",
       replace("space:", "space_file: nowhere.yaml\nspace:"),
       {"c.yaml:4: key 'space_file': expected either space or space_file, not both, found both"}},
      {"bad robots",
       replace("seed: 3", "seed: 3\nrobots: 0"),
       {"c.yaml:3: key 'robots': expected a whole number from 1 to 1024, found '0'"}},
      {"key given twice",
       replace("seed: 3", "seed: 3\nseed: 4"),
       {"c.yaml:3: key 'seed': expected each key once in a map, found it twice: on line 2 and "
        "line 3"}},
      {"a second document",
       good + "---\nlayer: other\n",
       {"c.yaml:11: expected one YAML document, found a second one (from line 11"}},
      {"huge noise",
       replace("noise_sd: 1", "noise_sd: 1e308"),
       {"c.yaml:3: key 'task.noise_sd': expected a number from 0 to 1e100, found '1e308'"}},
      {"huge robot time",
       replace("noise_sd: 1", "noise_sd: 1, seconds_per_trial: 1e308"),
       {"c.yaml:3: key 'task.seconds_per_trial': expected a number from 0 to 1e6 (s)"}},
      {"unknown task",
       replace("name: noisy_quadratic", "name: rosenbrock"),
       {"c.yaml:3: key 'task.name': expected one of the tasks {noisy_quadratic, bernoulli",
        "found 'rosenbrock'"}},
  };
  for (const auto& c : cases) {
    const auto cfg = dir_ / "c.yaml";
    std::filesystem::remove(cfg);
    if (!c.config.empty()) write("c.yaml", c.config);
    const auto f = learn({}, cfg.string(), "out");
    EXPECT_EQ(f.status, 2) << c.what << "\n" << f.err;
    for (const auto& m : c.messages)
      EXPECT_NE(f.err.find(m), std::string::npos) << c.what << ": " << f.err;
    EXPECT_EQ(f.err.rfind("laylearn: error: ", 0), 0u) << c.what << ": " << f.err;
    EXPECT_FALSE(std::filesystem::exists(dir_ / "out")) << c.what;
  }
}

TEST_F(LearnCommand, ASeedOutOfTheConfigsRangeIsRefusedNotWrapped) {
  const auto cfg = write("c.yaml", config_with(0)).string();
  for (const char* seed : {"-1", "18446744073709551616", "9223372036854775808", "3x"}) {
    const auto f = learn({"--seed", seed}, cfg, "out");
    EXPECT_EQ(f.status, 2) << seed << ": " << f.err;
    EXPECT_NE(f.err.find("expected a whole number from 0 to 9223372036854775807 (as a config's "
                         "seed), found '" + std::string(seed) + "'"),
              std::string::npos)
        << seed << ": " << f.err;
    EXPECT_FALSE(std::filesystem::exists(dir_ / "out")) << seed;
  }
  EXPECT_EQ(learn({"--seed", "9223372036854775807"}, cfg, "top").status, 0);
}

TEST_F(LearnCommand, RefusesToOverwriteARunAndACorruptCheckpoint) {
  const auto cfg = write("c.yaml", config_with(0)).string();
  ASSERT_EQ(learn({}, cfg, "out").status, 0);
  const std::string before = read(dir_ / "out/iterations.jsonl");
  auto f = learn({}, cfg, "out");
  EXPECT_EQ(f.status, 2);
  EXPECT_NE(
      f.err.find(
          "expected a new or empty directory (add --resume to continue the run in it), found a "
          "directory that already holds a run"),
      std::string::npos)
      << f.err;
  EXPECT_EQ(read(dir_ / "out/iterations.jsonl"), before);
  std::filesystem::remove(dir_ / "out/result.yaml");
  write("out/checkpoint.json", "{\"format\": \"laylearn checkpoint 1\", \"lay");
  f = learn({"--resume"}, cfg, "out");
  EXPECT_EQ(f.status, 2);
  EXPECT_NE(f.err.find("checkpoint.json: expected a checkpoint (JSON), found a corrupt file"),
            std::string::npos)
      << f.err;
  EXPECT_EQ(read(dir_ / "out/iterations.jsonl"), before);
  f = run_program({"learn", cfg, "--out", (dir_ / "x").string(), "--robots", "0"},
                  (dir_ / "log-x").string());
  EXPECT_EQ(f.status, 2) << f.err;
  EXPECT_FALSE(std::filesystem::exists(dir_ / "x"));
}

}  // namespace
}  // namespace laylearn
