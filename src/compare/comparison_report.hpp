// The results of a comparison (docs/comparison.md): comparison.json and comparison.md, computed
// from the measured runs. Pure functions of their input: the same runs give the same bytes.
#pragma once

#include <nlohmann/json.hpp>

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "compare/comparison_measure.hpp"
#include "core/task.hpp"

namespace laylearn {

struct LearnerOutcome {
  std::string name;
  nlohmann::json settings;
  std::vector<RunMeasure> runs;  // seeds 1..N in order
};

struct ComparisonInput {
  std::string config;  // CONFIG as given on the command line
  std::string layer, task, score_unit;
  std::int64_t budget_trials = 0;
  int trials_per_policy = 1, final_trials = 1, curve_trials = 1;
  int measure_block_trials = 0;  // 0: each measurement one evaluation
  std::vector<double> initial_scores;  // the initial policy on each seed's fresh trials
  std::vector<LearnerOutcome> learners;       // the finished learners, in the plan's order
  std::vector<std::string> learners_to_run;  // planned, not yet finished: a partial comparison
  // The interval every score lies in when the task has one (a success rate: [0, 1]): the plot's
  // bands are drawn inside it, the intervals in the tables are left as computed.
  std::optional<ValueRange> score_range;
};

// The fractions of the improvement reported in trials_to_fraction.
inline constexpr double kFractions[] = {0.5, 0.8, 0.9, 1.0};

// The learner whose final level the reading is about: policy_gradient when compared, else the
// first learner listed.
std::string reference_learner(const std::vector<LearnerOutcome>& learners);

// While learners are still to run the result is partial: "partial": true and "learners_to_run"
// are added, and the levels (best final, fractions) are those of the finished learners.
nlohmann::ordered_json comparison_json(const ComparisonInput& input);
std::string comparison_markdown(const nlohmann::ordered_json& comparison);

}  // namespace laylearn
