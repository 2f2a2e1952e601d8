// What a comparison will run (docs/comparison.md): every learner's run config, read and checked
// before anything is created, and the plan file that --resume holds a comparison to.
#pragma once

#include <yaml-cpp/yaml.h>

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "core/config_node.hpp"
#include "eval/backend.hpp"
#include "runs/learn_config.hpp"

namespace laylearn {

struct CompareRequest {
  std::filesystem::path config;
  std::vector<std::string> learners;  // registry names, in the order of the tables and plot
  int seeds = 0;                      // runs use seeds 1..seeds
  std::filesystem::path out;
  std::optional<std::int64_t> budget_trials;             // default: the config's budget.trials
  std::optional<int> robots;                             // default: the config's robots
  std::optional<int> final_trials;                       // default: the config's final_trials
  std::optional<int> curve_trials;                       // default: final_trials
  std::optional<int> measure_blocks;  // fresh trials in evaluations of this many (default: one)
  std::optional<std::filesystem::path> learners_config;  // a list of learner nodes
  bool resume = false;
  BackendOverride backend = {};  // over the config's backend: for the runs and the measurements
};

struct ComparePlan {
  LearnConfig base;  // the config as read, robots and final_trials set from the request
  std::vector<std::string> learners;
  std::vector<ConfigNode> learner_nodes;         // each learner's settings, aligned with `learners`
  std::vector<nlohmann::json> learner_settings;  // with every default filled in
  int seeds = 1;
  std::int64_t budget_trials = 0;
  int curve_trials = 1;
  int measure_block_trials = 0;  // 0: each measurement one evaluation (comparison_measure.hpp)

  // The learn config of one run: the learner's node, `budget: {trials: T}`, seed `seed`.
  LearnConfig run_config(std::size_t learner, int seed) const;
  // What comparison-plan.yaml holds (robots, which change no result, left out;
  // measure_block_trials only when set, so plans from before it still resume).
  YAML::Node to_yaml() const;
};

// Reads the config and the learners' settings and checks everything a comparison needs: known
// learners, no duplicates, seeds >= 1, a trial budget that allows each learner one iteration.
// Each learner's settings: its entry in --learners-config, else the config's learner node when
// the name matches, else the learner's defaults. Throws InputError; creates nothing.
ComparePlan make_compare_plan(const CompareRequest& request);

// The comma-separated --learners text as names (blank entries refused).
std::vector<std::string> split_learner_list(const std::string& text);

}  // namespace laylearn
