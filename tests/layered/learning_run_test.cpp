#include "runs/learning_run.hpp"

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <cmath>
#include <sstream>

#include "core/errors.hpp"
#include "core/format.hpp"
#include "core/policy_file.hpp"
#include "core/rng.hpp"
#include "core/run_log_records.hpp"
#include "learn/policy_gradient.hpp"
#include "run_fixture.hpp"
#include "runs/learn_config.hpp"
#include "tasks/benchmark_tasks.hpp"

namespace laylearn {
namespace {

const char* kConfig = R"(layer: q
seed: 7
task: {name: noisy_quadratic, optimum: {x: 3, y: -1}, noise_sd: 1, seconds_per_trial: 2}
space:
  - {name: x, initial: 0, increment: 0.5, lower: -10, upper: 10}
  - {name: y, initial: 0, increment: 0.5, lower: -1, upper: 10}
learner: {name: policy_gradient, policies_per_iteration: 5}
trials_per_policy: 3
budget: {iterations: 8}
final_trials: 4
)";

std::vector<nlohmann::json> lines(const std::string& text) {
  std::vector<nlohmann::json> out;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) out.push_back(nlohmann::json::parse(line));
  return out;
}

class LearningRun : public testing::TempDirTest {
 protected:
  LearnSummary run(const std::string& config_text, const std::string& out, bool resume = false) {
    std::ostringstream progress;
    LearnRequest request;
    request.config = write("config.yaml", config_text);
    request.out = dir_ / out;
    request.resume = resume;
    LearnSummary s = run_learning(request, progress);
    progress_ = progress.str();
    return s;
  }
  std::string progress_;
  std::string error_of(const std::string& config_text, const std::string& out,
                       bool resume = false) {
    try {
      run(config_text, out, resume);
    } catch (const InputError& e) {
      return e.what();
    }
    return "";
  }
};

TEST_F(LearningRun, ARobotCountOutsideOneTo1024IsRefusedBeforeAnyWork) {
  for (int robots : {0, 1025}) {
    std::ostringstream progress;
    LearnRequest request;
    request.config = write("config.yaml", kConfig);
    request.out = dir_ / ("r" + std::to_string(robots));
    request.robots = robots;
    try {
      run_learning(request, progress);
      FAIL() << robots;
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find("a whole number from 1 to 1024"), std::string::npos)
          << e.what();
    }
    EXPECT_FALSE(std::filesystem::exists(request.out));
  }
}

TEST_F(LearningRun, WritesEveryFileAndTheResultInThePolicyFormat) {
  const LearnSummary s = run(kConfig, "out");
  for (const char* f : {"config.yaml", "iterations.jsonl", "trials.jsonl", "timings.jsonl",
                        "checkpoint.json", "result.yaml"}) {
    EXPECT_TRUE(std::filesystem::exists(dir_ / "out" / f)) << f;
  }
  EXPECT_EQ(s.iterations, 8);
  EXPECT_EQ(s.trials, 8 * 5 * 3 + 4);
  EXPECT_EQ(s.robot_seconds, 2.0 * s.trials);
  const auto its = lines(read(dir_ / "out/iterations.jsonl"));
  ASSERT_EQ(its.size(), 8u);
  const ParameterSpace space({{"x", "", 0, 0.5, -10, 10}, {"y", "", 0, 0.5, -1, 10}});
  EXPECT_EQ(read_policy_file((dir_ / "out/result.yaml").string(), space),
            space.from_json(its.back()["next_base"], ""));
  const std::string result = read(dir_ / "out/result.yaml");
  EXPECT_NE(result.find("\ntask: \"noisy_quadratic\"\n"), std::string::npos) << result;
  EXPECT_NE(result.find("\ntrials: 124\nrobot_seconds: 248\n"), std::string::npos) << result;
  EXPECT_NE(result.find("\nscore: " + fmt_num(s.score) + "\n"), std::string::npos) << result;
  EXPECT_EQ(lines(read(dir_ / "out/trials.jsonl")).size(), 124u);
}

TEST_F(LearningRun, EachIterationLogsExactlyTheFieldsNeededToRecomputeIt) {
  run(kConfig, "out");
  const ParameterSpace space({{"x", "", 0, 0.5, -10, 10}, {"y", "", 0, 0.5, -1, 10}});
  const auto its = lines(read(dir_ / "out/iterations.jsonl"));
  nlohmann::json previous_next = {{"x", 0.0}, {"y", 0.0}};
  for (std::size_t i = 0; i < its.size(); ++i) {
    const auto& r = its[i];
    std::vector<std::string> keys;
    for (const auto& [k, v] : r.items()) keys.push_back(k);
    EXPECT_EQ(keys, (std::vector<std::string>{"base", "bounds", "include_base", "increments",
                                              "iteration", "learner", "next_base", "policies",
                                              "policies_per_iteration", "step_convention",
                                              "step_size"}));  // (nlohmann::json sorts them)
    EXPECT_EQ(r["iteration"], i);
    EXPECT_EQ(r["base"], previous_next);
    EXPECT_EQ(r["bounds"], (nlohmann::json{{"x", {-10, 10}}, {"y", {-1, 10}}}));
    // Recompute the update from the log alone.
    std::vector<Signs> signs;
    std::vector<double> scores;
    ASSERT_EQ(r["policies"].size(), 5u);
    for (const auto& p : r["policies"]) {
      EXPECT_EQ(p.size(), 4u);  // values, signs, score, trials
      Signs s(2);
      s << p["signs"]["x"].get<int>(), p["signs"]["y"].get<int>();
      signs.push_back(s);
      double sum = 0;
      for (const auto& t : p["trials"]) sum += t["value"].get<double>();
      EXPECT_EQ(p["score"].get<double>(), sum / 3);
      scores.push_back(p["score"]);
    }
    PolicyGradientSettings settings;
    settings.step_size = r["step_size"];
    const Policy next = policy_gradient_step(space, space.from_json(r["base"], ""),
                                             policy_gradient_adjustment(signs, scores), settings);
    EXPECT_EQ(space.to_json(next), r["next_base"]) << "iteration " << i;
    previous_next = r["next_base"];
  }
}

// The logs' one schema (core/run_log_records.hpp): every line the run wrote reads back into its
// record and writes out as the same bytes, so the writer and the readers cannot drift apart.
TEST_F(LearningRun, EveryLogLineIsItsRecordWrittenOut) {
  run(kConfig, "out");
  const auto each_line = [](const std::string& text, const auto& check) {
    std::istringstream in(text);
    int n = 0;
    for (std::string line; std::getline(in, line); ++n) check(line, n);
    return n;
  };
  const int iterations =
      each_line(read(dir_ / "out/iterations.jsonl"), [](const std::string& line, int n) {
        const IterationRecord r = IterationRecord::parse(line, "iterations.jsonl");
        EXPECT_EQ(r.iteration, n);
        EXPECT_EQ(r.learner, "policy_gradient");
        EXPECT_EQ(r.policies.size(), 5u);
        ASSERT_NE(r.base_policy(), nullptr);  // the policy gradient evaluates its base
        EXPECT_EQ(r.to_json().dump(), line);
      });
  EXPECT_EQ(iterations, 8);
  int finals = 0;
  const int trials = each_line(read(dir_ / "out/trials.jsonl"), [&](const std::string& line, int) {
    const TrialRecord r = TrialRecord::parse(line, "trials.jsonl");
    finals += r.final();
    EXPECT_EQ(r.outcome.robot_seconds, 2.0);
    EXPECT_EQ(r.to_json().dump(), line);
  });
  EXPECT_EQ(trials, 8 * 5 * 3 + 4);
  EXPECT_EQ(finals, 4);
}

TEST(RunLogRecords, ALineMissingAKeyIsRefusedNamingItAndNaNReadsBackFromNull) {
  const std::string good =
      R"({"iteration":0,"learner":"l","base":{"x":1},"increments":{},"bounds":{},"policies":)"
      R"([{"values":{"x":1},"score":null,"trials":[{"value":null,"robot_seconds":2.0,"detail":{}}]}],)"
      R"("next_base":{"x":2}})";
  const IterationRecord r = IterationRecord::parse(good, "f:1");
  EXPECT_TRUE(std::isnan(r.policies.at(0).score));
  EXPECT_TRUE(std::isnan(r.policies.at(0).trials.at(0).value));
  EXPECT_EQ(r.to_json().dump(), good);
  std::string no_next = good;
  no_next.erase(no_next.find(R"(,"next_base")"));
  no_next += "}";
  try {
    IterationRecord::parse(no_next, "f:1");
    ADD_FAILURE() << "accepted a record without next_base";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()), "f:1: key 'next_base': expected an object, found none");
  }
  try {
    TrialRecord::parse(R"({"iteration":"first","policy":0,"trial":0})", "t:3");
    ADD_FAILURE() << "accepted a trial of iteration \"first\"";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()),
              "t:3: key 'iteration': expected an iteration number or \"final\", found \"first\"");
  }
}

// A task that re-opens lower-layer parameters (task.reopen) leaves its joint result split into
// parts/: the task's own parameters and the lower policy with the re-opened ones as learned.
TEST_F(LearningRun, AReopeningTaskLeavesItsOwnAndTheRefinedLowerPolicyInParts) {
  write("lower.yaml", "policy: {a: 3, b: -2}\nscore: 1\n");
  const std::string config = R"(layer: top
seed: 3
task: {name: shifted_quadratic, lower: lower.yaml, offset: {x: 1}, shift: {x: a, y: b},
       noise_sd: 0.5, reopen: {lower: [a]}}
space:
  - {name: x, initial: 0, increment: 0.5, lower: -10, upper: 10}
  - {name: y, initial: 0, increment: 0.5, lower: -10, upper: 10}
  - {name: lower.a, initial: 3, increment: 0.5, lower: -10, upper: 10}
learner: {name: policy_gradient, policies_per_iteration: 4}
trials_per_policy: 2
budget: {iterations: 3}
final_trials: 2
)";
  run(config, "out");
  const ParameterSpace joint(
      {{"x", "", 0, 0.5, -10, 10}, {"y", "", 0, 0.5, -10, 10}, {"lower.a", "", 3, 0.5, -10, 10}});
  const Policy learned = read_policy_file((dir_ / "out/result.yaml").string(), joint);
  const ParameterSpace own({{"x", "", 0, 0.5, -10, 10}, {"y", "", 0, 0.5, -10, 10}});
  EXPECT_EQ(read_policy_file((dir_ / "out/parts/own.yaml").string(), own), learned.head(2).eval());
  const ParameterSpace lower({{"a", "", 0, 1, -100, 100}, {"b", "", 0, 1, -100, 100}});
  const Policy refined = read_policy_file((dir_ / "out/parts/lower.yaml").string(), lower);
  EXPECT_EQ(refined[0], learned[2]);  // the re-opened a, as learned
  EXPECT_EQ(refined[1], -2.0);        // b, as the lower policy has it
  const ConfigNode part = ConfigNode::load_file((dir_ / "out/parts/lower.yaml").string());
  EXPECT_EQ(part.at("refined_by").as_string(), "top");
  EXPECT_EQ(part.at("original").as_string(), (dir_ / "lower.yaml").string());
}

TEST_F(LearningRun, TrialsAreSeededFromRunLayerIterationPolicyAndTrial) {
  run(kConfig, "out");
  const ParameterSpace space({{"x", "", 0, 0.5, -10, 10}, {"y", "", 0, 0.5, -1, 10}});
  NoisyQuadratic task(space, Eigen::Vector2d(3, -1), Eigen::Vector2d(1, 1), 1, {});
  const auto its = lines(read(dir_ / "out/iterations.jsonl"));
  for (std::uint64_t i : {0, 5}) {
    for (std::uint64_t p : {0, 3}) {
      for (std::uint64_t k : {0, 2}) {
        Rng rng(Seed(7).child("q").child(i).child(p).child(k));
        const Policy values = space.from_json(its[i]["policies"][p]["values"], "");
        EXPECT_EQ(its[i]["policies"][p]["trials"][k]["value"].get<double>(),
                  task.draw(values, rng).value);
      }
    }
  }
  // Trial log lines carry the same values as the iteration log.
  const auto trials = lines(read(dir_ / "out/trials.jsonl"));
  EXPECT_EQ(trials[0], (nlohmann::json{{"iteration", 0},
                                       {"policy", 0},
                                       {"trial", 0},
                                       {"value", its[0]["policies"][0]["trials"][0]["value"]},
                                       {"robot_seconds", 2.0},
                                       {"detail", nlohmann::json::object()}}));
  EXPECT_EQ(trials.back()["iteration"], "final");
}

TEST_F(LearningRun, NeverStartsAnIterationThatWouldPassTheTrialBudget) {
  std::string config = kConfig;
  config.replace(config.find("budget: {iterations: 8}"), 23, "budget: {trials: 100}");
  const LearnSummary s = run(config, "out");
  EXPECT_EQ(s.iterations, 6);   // 6 x 15 = 90; a seventh would need 105
  EXPECT_EQ(s.trials, 90 + 4);  // the final evaluation comes on top
}

TEST_F(LearningRun, TheSavedConfigIsCompleteAndReproducesTheRun) {
  run(kConfig, "a");
  const std::string saved = read(dir_ / "a/config.yaml");
  EXPECT_NE(saved.find("step_convention: per_increment"), std::string::npos) << saved;
  EXPECT_NE(saved.find("robots: 1"), std::string::npos) << saved;
  run(saved, "b");
  EXPECT_EQ(read(dir_ / "b/iterations.jsonl"), read(dir_ / "a/iterations.jsonl"));
  EXPECT_EQ(read(dir_ / "b/result.yaml"), read(dir_ / "a/result.yaml"));
}

TEST_F(LearningRun, ResumingFromAnyCheckpointReproducesTheRun) {
  run(kConfig, "full");
  // Stop a copy after 3 iterations by hand: cut the logs to the checkpoint it would have had.
  std::string config = kConfig;
  config.replace(config.find("iterations: 8"), 13, "iterations: 3");
  run(config, "part");
  std::filesystem::remove(dir_ / "part/result.yaml");
  // Simulate a kill in iteration 3: some trials of it are logged, the checkpoint is older.
  {
    std::ofstream(dir_ / "part/trials.jsonl", std::ios::app)
        << "{\"iteration\":3,\"policy\":0,\"tr";
  }
  // The run config says 3 iterations; rewrite it to 8 so the resume matches the full config.
  std::filesystem::copy_file(dir_ / "full/config.yaml", dir_ / "part/config.yaml",
                             std::filesystem::copy_options::overwrite_existing);
  run(kConfig, "part", true);
  EXPECT_EQ(read(dir_ / "part/iterations.jsonl"), read(dir_ / "full/iterations.jsonl"));
  EXPECT_EQ(read(dir_ / "part/result.yaml"), read(dir_ / "full/result.yaml"));
  EXPECT_EQ(read(dir_ / "part/trials.jsonl"), read(dir_ / "full/trials.jsonl"));
}

TEST_F(LearningRun, RefusesToOverwriteARunOrResumeAMismatchedOne) {
  run(kConfig, "out");
  const std::string out = (dir_ / "out").string();
  EXPECT_EQ(error_of(kConfig, "out"),
            out +
                ": key '--out': expected a new or empty directory (add --resume to "
                "continue the run in it), found a directory that already holds a run");
  EXPECT_EQ(error_of(kConfig, "out", true), out +
                                                ": key '--resume': expected an unfinished run, "
                                                "found a finished run (result.yaml exists)");
  std::filesystem::remove(dir_ / "out/result.yaml");
  std::string other = kConfig;
  other.replace(other.find("seed: 7"), 7, "seed: 8");
  EXPECT_EQ(error_of(other, "out", true), out +
                                              "/config.yaml: key 'seed': expected the same value "
                                              "as the config given now (a resumed run must "
                                              "keep its config), found a different value");
  write("a-file", "x\n");
  EXPECT_EQ(error_of(kConfig, "a-file/run"),
            (dir_ / "a-file/run").string() +
                ": key '--out': expected a directory that can be made, found '" +
                (dir_ / "a-file").string() + "' in its path, which is not a directory");
  EXPECT_EQ(error_of(kConfig, "nothing-here", true),
            (dir_ / "nothing-here").string() +
                ": key '--resume': expected a run directory to resume, found no such directory");
  EXPECT_FALSE(std::filesystem::exists(dir_ / "nothing-here"));
}

TEST_F(LearningRun, AFolderHoldingOnlyTheConfigOfARunThatNeverBeganIsTakenOver) {
  run(kConfig, "whole");
  // What a kill in the run's first milliseconds leaves: config.yaml (or its temporary file, torn
  // or whole), perhaps the first checkpoint's temporary file.
  const std::vector<std::vector<std::string>> leftovers = {
      {"config.yaml"}, {"config.yaml.tmp"}, {"config.yaml", "checkpoint.json.tmp"}};
  int k = 0;
  for (const auto& files : leftovers) {
    for (const bool resume : {false, true}) {
      const std::string out = "early-" + std::to_string(k++);
      std::filesystem::create_directories(dir_ / out);
      for (const std::string& f : files) write(out + "/" + f, "layer: q\nseed: 7\ntask: {na");
      run(kConfig, out, resume);
      EXPECT_NE(progress_.find((dir_ / out).string() +
                               " holds only the config of a run stopped before its first "
                               "checkpoint (nothing was learned): starting the run afresh in it"),
                std::string::npos)
          << progress_;
      for (const char* f : {"config.yaml", "iterations.jsonl", "result.yaml"})
        EXPECT_EQ(read(dir_ / out / f), read(dir_ / "whole" / f)) << out << " " << f;
      EXPECT_FALSE(std::filesystem::exists(dir_ / out / "config.yaml.tmp"));
      EXPECT_FALSE(std::filesystem::exists(dir_ / out / "checkpoint.json.tmp"));
    }
  }
  // Anything else in the folder and it is not taken over.
  std::filesystem::create_directories(dir_ / "other");
  write("other/config.yaml", "layer: q\n");
  write("other/notes.txt", "mine\n");
  EXPECT_NE(error_of(kConfig, "other").find("found a directory that already holds a run"),
            std::string::npos);
  EXPECT_EQ(error_of(kConfig, "other", true).rfind((dir_ / "other/config.yaml").string() + ": key ", 0),
            0u);
  EXPECT_EQ(read(dir_ / "other/notes.txt"), "mine\n");
}

TEST_F(LearningRun, RefusesACorruptOrMismatchedCheckpoint) {
  std::string config = kConfig;
  config.replace(config.find("iterations: 8"), 13, "iterations: 2");
  run(config, "out");
  std::filesystem::remove(dir_ / "out/result.yaml");
  const auto cp = dir_ / "out/checkpoint.json";
  const std::string good = read(cp);
  const std::string name = cp.string();
  auto with = [&](const std::string& text) {
    write("out/checkpoint.json", text);
    return error_of(config, "out", true);
  };
  EXPECT_EQ(with(good.substr(0, good.size() / 2))
                .rfind(name + ": expected a checkpoint (JSON), found a corrupt file", 0),
            0u);
  auto j = nlohmann::json::parse(good);
  auto edit = [&](const char* key, nlohmann::json v) {
    auto k = j;
    k[key] = v;
    return with(k.dump());
  };
  EXPECT_EQ(edit("iterations", "two"),
            name + ": key 'iterations': expected a whole number >= 0, found \"two\"");
  EXPECT_EQ(edit("learner", "cma_es"),
            name + ": key 'learner': expected 'policy_gradient', found 'cma_es'");
  EXPECT_EQ(edit("iterations_bytes", 99999999),
            (dir_ / "out/iterations.jsonl").string() +
                ": expected at least the 99999999 bytes the checkpoint records, found " +
                std::to_string(std::filesystem::file_size(dir_ / "out/iterations.jsonl")) +
                " bytes");
  EXPECT_EQ(edit("iterations", 1)
                .find(name + ": key 'iterations_bytes': expected the length of 1 whole lines"),
            0u);
  auto state = j["learner_state"];
  state["base"]["x"] = 99;
  EXPECT_EQ(edit("learner_state", state)
                .find(name + ": key 'learner_state': expected a state of learner "
                             "'policy_gradient' for this space, found one that does not fit"),
            0u);
  std::filesystem::remove(cp);
  EXPECT_EQ(with("").find(name + ": expected a checkpoint"), 0u);
  std::filesystem::remove(cp);
  EXPECT_EQ(error_of(config, "out", true),
            name + ": expected a checkpoint file, found no such file or no permission");
  // Nothing was changed by the refusals: the good checkpoint resumes.
  write("out/checkpoint.json", good);
  EXPECT_EQ(run(config, "out", true).iterations, 2);
}

}  // namespace
}  // namespace laylearn
