// Measuring the runs of a comparison (docs/comparison.md): each run's recommendations, read from
// its iteration log, scored on fresh trials that are the same for every learner of a seed.
#pragma once

#include <nlohmann/json.hpp>

#include <cstdint>
#include <filesystem>
#include <vector>

#include "core/parameter_space.hpp"
#include "core/seed.hpp"
#include "core/task.hpp"
#include "eval/evaluator.hpp"
#include "compare/comparison_stats.hpp"
#include "runs/run_directory.hpp"

namespace laylearn {

// The recommendation before the first iteration and after each one, with the learning trials
// and robot time spent until it was made (scores not yet measured).
struct RunTrace {
  std::vector<Policy> recommendations;
  std::vector<CurveSample> points;  // aligned with recommendations
};
// Throws InputError for a log that is not a run's iterations.jsonl.
RunTrace read_run_trace(const std::filesystem::path& iterations_file, const ParameterSpace& space);

// A finished run, measured.
struct RunMeasure {
  double final_score = 0;   // result.yaml's score: run_learning's final evaluation
  std::int64_t trials = 0;  // learning trials (the final evaluation not included)
  double robot_seconds = 0;
  std::vector<CurveSample> curve;

  nlohmann::json to_json() const;
  static RunMeasure from_json(const nlohmann::json& j);  // throws nlohmann::json::exception
};

// How a measurement's fresh trials are run. block_trials 0: one evaluation of all of them seeded
// `seed` (run_learning's final evaluation is such a one). block_trials B > 0: evaluations of B
// trials each (the last may be shorter), block b seeded seed.child("block").child(b), so that a
// task whose trials follow on from each other (ball acquisition's continuous mode) starts afresh
// every B trials; the score is the task's aggregate of all the blocks' trials.
struct FreshTrials {
  Seed seed;
  int block_trials = 0;
};
// The evaluations of `trials` fresh trials of `policy`.
std::vector<EvalJob> fresh_jobs(const Policy& policy, int trials, const FreshTrials& fresh);
// Runs `fresh_jobs` and aggregates: the policy's score on those trials.
double fresh_score(const Task& task, Evaluator& evaluator, const Policy& policy, int trials,
                   const FreshTrials& fresh);

// Scores every recommendation of the finished run in `dir` on `curve_trials` fresh trials (a
// policy recommended more than once is evaluated once: its trials are the same). The final
// score: with one continuous block, result.yaml's (run_learning's final evaluation, on the same
// seed); with blocks, the run's result policy measured on `final_trials` fresh trials in blocks
// (of which the curve's trials are the first).
RunMeasure measure_run(const RunDirectory& dir, const ParameterSpace& space, const Task& task,
                       Evaluator& evaluator, const FreshTrials& fresh, int curve_trials,
                       int final_trials);

// The fresh-trial seed of a run seed: run_learning's final evaluation seed, which no learning
// iteration draws from and every learner of the same seed shares.
Seed fresh_trials_seed(std::uint64_t run_seed, const std::string& layer);

}  // namespace laylearn
