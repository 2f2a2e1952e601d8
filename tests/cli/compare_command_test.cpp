#include <gtest/gtest.h>
#include <sys/stat.h>
#include <nlohmann/json.hpp>

#include <filesystem>

#include "../layered/run_fixture.hpp"
#include "core/config_node.hpp"
#include "run_program.hpp"

namespace laylearn {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;
using testing::run_program;

const std::string kBernoulli = std::string(LAYLEARN_SOURCE_DIR) + "/configs/bernoulli.yaml";
const std::vector<std::string> kLearners = {"policy_gradient", "random_search", "cmaes"};

// The bernoulli benchmark with trials that take real time, so that a kill lands mid-run.
const char* kSlowConfig = R"(layer: slow
seed: 1
task:
  name: bernoulli
  optimum: {a: 3, b: -2}
  width: {a: 3, b: 3}
  p_min: 0.1
  p_max: 0.9
  trial_wall_ms: 1
space:
  - {name: a, initial: 0, increment: 0.5, lower: -10, upper: 10}
  - {name: b, initial: 0, increment: 0.5, lower: -10, upper: 10}
learner: {name: policy_gradient, policies_per_iteration: 8}
trials_per_policy: 4
budget: {trials: 160}
final_trials: 20
)";

class CompareCommand : public testing::TempDirTest {
 protected:
  testing::Finished compare(const std::vector<std::string>& args, const std::string& log) {
    std::vector<std::string> all = {"compare"};
    all.insert(all.end(), args.begin(), args.end());
    return run_program(all, (dir_ / ("log-" + log)).string());
  }
  // The CI comparison: three learners, two seeds, 384 trials each (4 policy-gradient
  // iterations of the paper's 8 policies x 12 trials).
  testing::Finished ci_comparison(const std::string& out) {
    return compare({kBernoulli, "--learners", "policy_gradient,random_search,cmaes", "--seeds", "2",
                    "--budget-trials", "384", "--out", (dir_ / out).string()},
                   out);
  }
  static json load(const fs::path& p) { return json::parse(read(p)); }
};

TEST_F(CompareCommand, ComparesThreeLearnersOnTheBernoulliBenchmark) {
  const auto f = ci_comparison("a");
  ASSERT_EQ(f.status, 0) << f.err;
  EXPECT_NE(f.err.find("[cmaes seed 2/2, run 6/6] iteration 4: "), std::string::npos) << f.err;
  EXPECT_NE(f.err.find("[policy_gradient seed 1/2, run 1/6] learning in "), std::string::npos) << f.err;
  // The table is written as each learner finishes, partial until the last.
  EXPECT_NE(f.err.find("partial comparison written (1 of 3 learners): "), std::string::npos);
  EXPECT_NE(f.err.find("partial comparison written (2 of 3 learners): "), std::string::npos);
  EXPECT_LT(f.err.find("partial comparison written (2 of 3 learners): "),
            f.err.find("[cmaes seed 1/2, run 5/6] learning in "));
  EXPECT_NE(f.err.find("\ncomparison written: "), std::string::npos);
  // The initial policy is measured (and said so) before the first table.
  EXPECT_LT(f.err.find("[initial policy seed 2/2] score "),
            f.err.find("partial comparison written (1 of 3 learners): "));
  const json c = load(dir_ / "a/comparison.json");
  EXPECT_FALSE(c.contains("partial"));
  EXPECT_FALSE(c.contains("learners_to_run"));
  EXPECT_EQ(c["seeds"], json::parse("[1, 2]"));
  EXPECT_EQ(c["budget_trials"], 384);
  EXPECT_EQ(c["final_trials"], 100);  // the config's
  ASSERT_EQ(c["learners"].size(), 3u);
  for (const std::string& name : kLearners) {
    SCOPED_TRACE(name);
    ASSERT_TRUE(c["learners"].contains(name));
    const json& l = c["learners"][name];
    ASSERT_EQ(l["final_scores"].size(), 2u);
    double sum = 0;
    for (const json& s : l["final_scores"]) {
      EXPECT_GE(s.get<double>(), 0);
      EXPECT_LE(s.get<double>(), 1);
      sum += s.get<double>();
      // 100 trials of 0 or 1: a multiple of 0.01.
      EXPECT_NEAR(s.get<double>() * 100, std::round(s.get<double>() * 100), 1e-9);
    }
    EXPECT_NEAR(l["final_score_mean"].get<double>(), sum / 2, 1e-12);
    const double lo = l["final_score_ci95"][0], hi = l["final_score_ci95"][1];
    EXPECT_LE(lo, l["final_score_mean"].get<double>());
    EXPECT_GE(hi, l["final_score_mean"].get<double>());
    // The curve starts at the initial policy and ends at the final recommendation, scored on the
    // same fresh trials: its last mean is the final mean.
    ASSERT_GE(l["curve"].size(), 2u);
    EXPECT_EQ(l["curve"][0]["trials"], 0);
    EXPECT_DOUBLE_EQ(l["curve"][0]["score"].get<double>(),
                     c["initial_policy"]["score_mean"].get<double>());
    EXPECT_DOUBLE_EQ(l["curve"].back()["score"].get<double>(), l["final_score_mean"].get<double>());
    EXPECT_LE(l["trials"].get<double>(), 384);
    for (const char* key : {"0.5", "0.8", "0.9", "1.0"}) {
      ASSERT_TRUE(l["trials_to_fraction"].contains(key)) << key;
      EXPECT_EQ(l["trials_to_fraction"][key]["trials_per_seed"].size(), 2u);
    }
  }
  // 4 iterations of 8 x 12 trials; random search's 15-policy batches fit twice (360 trials).
  EXPECT_EQ(c["learners"]["policy_gradient"]["trials"], 384.0);
  EXPECT_EQ(c["learners"]["random_search"]["trials"], 360.0);
  // The benchmark's initial policy succeeds about 27% of the time (configs/bernoulli.yaml);
  // four policy-gradient iterations move it uphill on both seeds.
  const double initial = c["initial_policy"]["score_mean"];
  EXPECT_GT(initial, 0.15);
  EXPECT_LT(initial, 0.4);
  EXPECT_GT(c["learners"]["policy_gradient"]["final_score_mean"].get<double>(), initial + 0.05);
  EXPECT_EQ(c["reference"]["learner"], "policy_gradient");

  const std::string svg = read(dir_ / "a/comparison.svg");
  EXPECT_EQ(svg.rfind("<?xml", 0), 0u);
  EXPECT_NE(svg.find("<svg"), std::string::npos);
  EXPECT_NE(svg.find("xmlns=\"http://www.w3.org/2000/svg\""), std::string::npos);
  EXPECT_EQ(svg.substr(svg.find_last_not_of("\n") - 5, 6), "</svg>");
  for (const std::string& name : kLearners) {
    EXPECT_NE(svg.find(">" + name + "</text>"), std::string::npos) << name;
  }
  const std::string md = read(dir_ / "a/comparison.md");
  EXPECT_NE(md.find("| random_search | "), std::string::npos) << md;
  EXPECT_NE(md.find("**Reading.** policy_gradient's final level is "), std::string::npos) << md;

  // The same command again gives the same bytes.
  ASSERT_EQ(ci_comparison("b").status, 0);
  EXPECT_EQ(read(dir_ / "b/comparison.json"), read(dir_ / "a/comparison.json"));
  EXPECT_EQ(read(dir_ / "b/comparison.md"), md);
}

TEST_F(CompareCommand, LearnersConfigSetsEachLearnersSettings) {
  const auto settings = write("learners.yaml",
                              "- {name: random_search, policies_per_iteration: 8}\n"
                              "- {name: hill_climb, policies_per_iteration: 8, step: 2}\n");
  const auto f = compare({kBernoulli, "--learners", "random_search,hill_climb", "--seeds", "1",
                          "--budget-trials", "192", "--final-trials", "20", "--learners-config",
                          settings.string(), "--out", (dir_ / "o").string()},
                         "o");
  ASSERT_EQ(f.status, 0) << f.err;
  const json c = load(dir_ / "o/comparison.json");
  EXPECT_EQ(c["learners"]["random_search"]["settings"]["policies_per_iteration"], 8);
  EXPECT_EQ(c["learners"]["random_search"]["trials"], 192.0);
  EXPECT_EQ(c["learners"]["hill_climb"]["settings"]["step"], 2.0);
  EXPECT_TRUE(c["learners"]["hill_climb"]["final_score_ci95"].is_null());
  EXPECT_EQ(c["learners"]["hill_climb"]["final_score_ci95_note"],
            "one seed: no interval over seeds");
  EXPECT_NE(read(dir_ / "o/comparison.md").find("(one seed)"), std::string::npos);
}

struct BadCase {
  std::vector<std::string> args;
  std::string message;
};

// Measured in blocks: the plan and the results say so, the final score is the compare's own
// measure of the result policy (not run_learning's final evaluation), and a resume must keep it.
TEST_F(CompareCommand, MeasuresInBlocksWhenAsked) {
  const std::string cfg = write("slow.yaml", kSlowConfig).string();
  const std::vector<std::string> args = {
      cfg, "--learners", "policy_gradient,random_search", "--seeds", "2", "--measure-blocks", "4"};
  std::vector<std::string> a = args;
  a.insert(a.end(), {"--out", (dir_ / "blocks").string()});
  const auto f = compare(a, "blocks");
  ASSERT_EQ(f.status, 0) << f.err;
  EXPECT_NE(read(dir_ / "blocks/comparison-plan.yaml").find("measure_block_trials: 4"),
            std::string::npos);
  const json c = load(dir_ / "blocks/comparison.json");
  EXPECT_EQ(c["measure_block_trials"], 4);
  EXPECT_NE(read(dir_ / "blocks/comparison.md")
                .find("Fresh trials run in evaluations of 4, each "
                      "starting afresh."),
            std::string::npos);
  const json result_scores = json::array(
      {ConfigNode::load_file((dir_ / "blocks/runs/policy_gradient/seed-1/result.yaml").string())
           .at("score")
           .as_double(),
       ConfigNode::load_file((dir_ / "blocks/runs/policy_gradient/seed-2/result.yaml").string())
           .at("score")
           .as_double()});
  EXPECT_NE(c["learners"]["policy_gradient"]["final_scores"], result_scores);
  // 20 trials in blocks of 4: a multiple of 1/20.
  for (const json& s : c["learners"]["policy_gradient"]["final_scores"]) {
    EXPECT_NEAR(s.get<double>() * 20, std::round(s.get<double>() * 20), 1e-9);
  }
  // Without the option a plan without blocks is not the same comparison.
  const auto refused = compare({cfg, "--learners", "policy_gradient,random_search", "--seeds", "2",
                                "--out", (dir_ / "blocks").string(), "--resume"},
                               "refused");
  EXPECT_EQ(refused.status, 2);
  EXPECT_NE(refused.err.find("measure_block_trials"), std::string::npos) << refused.err;
}

TEST_F(CompareCommand, RefusesBadInputBeforeCreatingAnything) {
  const std::string it_only = write("it.yaml",
                                    [] {
                                      std::string s = kSlowConfig;
                                      s.replace(s.find("{trials: 160}"), 13, "{iterations: 3}");
                                      return s;
                                    }())
                                  .string();
  const std::string unknown = write("unknown.yaml", "- {name: annealing}\n").string();
  const std::string twice = write("twice.yaml", "- {name: cmaes}\n- {name: cmaes}\n").string();
  const std::string bad_setting = write("bad.yaml", "- {name: cmaes, sigma0: -1}\n").string();
  const std::vector<BadCase> cases = {
      {{kBernoulli, "--learners", "policy_gradient,annealing", "--seeds", "2"},
       "one of the learners {policy_gradient, "},
      {{kBernoulli, "--learners", "cmaes,cmaes", "--seeds", "2"}, "'cmaes' twice"},
      {{kBernoulli, "--learners", "cmaes,", "--seeds", "2"}, "none blank"},
      {{kBernoulli, "--learners", "cmaes", "--seeds", "0"}, "--seeds"},
      {{kBernoulli, "--learners", "policy_gradient", "--seeds", "2", "--budget-trials", "95"},
       "at least 96 trials (one iteration of policy_gradient: 8 policies x 12 trials per policy)"},
      {{kBernoulli, "--learners", "random_search", "--seeds", "2", "--budget-trials", "100"},
       "at least 180 trials"},
      {{it_only, "--learners", "cmaes", "--seeds", "2"}, "budget.trials"},
      {{kBernoulli, "--learners", "cmaes", "--seeds", "2", "--measure-blocks", "0"},
       "key '--measure-blocks': expected a whole number >= 1, found 0"},
      {{kBernoulli, "--learners", "cmaes", "--seeds", "2", "--learners-config", unknown},
       "unknown.yaml:1: key '[0].name'"},
      {{kBernoulli, "--learners", "cmaes", "--seeds", "2", "--learners-config", twice},
       "'cmaes' again"},
      {{kBernoulli, "--learners", "cmaes", "--seeds", "2", "--learners-config", bad_setting},
       "bad.yaml:1: key '[0].sigma0'"},
  };
  for (std::size_t i = 0; i < cases.size(); ++i) {
    SCOPED_TRACE(i);
    std::vector<std::string> args = cases[i].args;
    if (std::find(args.begin(), args.end(), "--budget-trials") == args.end() &&
        args[0] == kBernoulli) {
      args.insert(args.end(), {"--budget-trials", "384"});
    }
    const fs::path out = dir_ / ("bad" + std::to_string(i));
    args.insert(args.end(), {"--out", out.string()});
    const auto f = compare(args, "bad" + std::to_string(i));
    EXPECT_EQ(f.status, 2) << f.err;
    EXPECT_NE(f.err.find(cases[i].message), std::string::npos) << f.err;
    EXPECT_FALSE(fs::exists(out));
  }
  // An output directory holding something else, or a finished comparison, is not touched.
  fs::create_directories(dir_ / "full");
  write("full/x", "x");
  const auto f = compare({kBernoulli, "--learners", "cmaes", "--seeds", "1", "--budget-trials",
                          "96", "--out", (dir_ / "full").string()},
                         "full");
  EXPECT_EQ(f.status, 2);
  EXPECT_NE(f.err.find("a new or empty directory"), std::string::npos) << f.err;
}

TEST_F(CompareCommand, WithoutGnuplotFailsClearlyBeforeAnyWork) {
  const fs::path out = dir_ / "o";
  const pid_t pid = ::fork();
  if (pid == 0) {
    std::vector<std::string> args = {
        LAYLEARN_BINARY,   "compare", kBernoulli, "--learners", "cmaes", "--seeds", "1",
        "--budget-trials", "96",      "--out",    out.string()};
    std::vector<char*> argv;
    for (auto& a : args) argv.push_back(a.data());
    argv.push_back(nullptr);
    std::string path = "PATH=" + (dir_ / "no-such-dir").string();
    char* env[] = {path.data(), nullptr};
    const int err = ::open((dir_ / "err").c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    ::dup2(err, 2);
    ::execve(args[0].c_str(), argv.data(), env);
    ::_exit(127);
  }
  int raw = 0;
  ::waitpid(pid, &raw, 0);
  ASSERT_TRUE(WIFEXITED(raw));
  EXPECT_EQ(WEXITSTATUS(raw), 1);
  EXPECT_NE(read(dir_ / "err").find("gnuplot not found on PATH"), std::string::npos);
  EXPECT_NE(read(dir_ / "err").find("gnuplot-nox"), std::string::npos);
  EXPECT_FALSE(fs::exists(out));
}

TEST_F(CompareCommand, AKilledComparisonResumesToTheSameResults) {
  const std::string cfg = write("slow.yaml", kSlowConfig).string();
  const std::vector<std::string> args = {cfg, "--learners", "policy_gradient,random_search,cmaes",
                                         "--seeds", "2"};
  auto with_out = [&](const std::string& out) {
    std::vector<std::string> a = args;
    a.insert(a.end(), {"--out", (dir_ / out).string()});
    return a;
  };
  ASSERT_EQ(compare(with_out("whole"), "whole").status, 0);

  // Kill once cmaes's first run has logged an iteration: policy_gradient is finished by then.
  std::vector<std::string> all = {"compare"};
  for (const auto& a : with_out("cut")) all.push_back(a);
  ASSERT_EQ(testing::kill_after_lines(all, (dir_ / "log-cut").string(),
                                      dir_ / "cut/runs/cmaes/seed-1/iterations.jsonl", 1)
                .status,
            -SIGKILL);
  // The two finished learners' table is there, marked partial.
  const json partial = load(dir_ / "cut/comparison.json");
  EXPECT_EQ(partial["partial"], true);
  EXPECT_EQ(partial["learners_to_run"], json::parse(R"(["cmaes"])"));
  ASSERT_EQ(partial["learners"].size(), 2u);
  EXPECT_TRUE(partial["learners"].contains("random_search"));
  EXPECT_EQ(partial["learners"]["policy_gradient"],
            load(dir_ / "whole/comparison.json")["learners"]["policy_gradient"]);
  EXPECT_NE(read(dir_ / "cut/comparison.md")
                .find("**Partial: 2 of 3 learners finished; still to run: cmaes.**"),
            std::string::npos);
  const fs::path finished = dir_ / "cut/runs/policy_gradient/seed-1/result.yaml";
  ASSERT_TRUE(fs::exists(finished));
  const std::string finished_log = read(dir_ / "cut/runs/policy_gradient/seed-1/trials.jsonl");
  const auto finished_time = fs::last_write_time(finished);

  // A resume with other settings is refused, naming what changed.
  std::vector<std::string> changed = with_out("cut");
  changed.insert(changed.end(), {"--resume", "--budget-trials", "200"});
  const auto refused = compare(changed, "changed");
  EXPECT_EQ(refused.status, 2);
  EXPECT_NE(refused.err.find("comparison-plan.yaml: key 'budget_trials'"), std::string::npos)
      << refused.err;

  std::vector<std::string> resume = with_out("cut");
  resume.push_back("--resume");
  const auto f = compare(resume, "resume");
  ASSERT_EQ(f.status, 0) << f.err;
  EXPECT_NE(f.err.find("[policy_gradient seed 1/2, run 1/6] finished earlier"), std::string::npos) << f.err;
  EXPECT_NE(f.err.find("[cmaes seed 1/2, run 5/6] resuming "), std::string::npos) << f.err;
  EXPECT_EQ(read(dir_ / "cut/comparison.json"), read(dir_ / "whole/comparison.json"));
  EXPECT_EQ(read(dir_ / "cut/runs/cmaes/seed-1/iterations.jsonl"),
            read(dir_ / "whole/runs/cmaes/seed-1/iterations.jsonl"));
  EXPECT_EQ(read(dir_ / "cut/runs/policy_gradient/seed-1/trials.jsonl"), finished_log);
  EXPECT_EQ(fs::last_write_time(finished), finished_time);
}

}  // namespace
}  // namespace laylearn
