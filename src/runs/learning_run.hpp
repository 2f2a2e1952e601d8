// One layer's learning run: the bookkeeping written once around any learner (issue 2, item 7):
// the iteration loop, the budget, the logs, checkpoints and resume, and the final result.
#pragma once

#include <cstdint>
#include <filesystem>
#include <optional>
#include <ostream>
#include <string>

#include "eval/backend.hpp"
#include "runs/learn_config.hpp"

namespace laylearn {

class RobotPool;
class LearningObserver;

struct LearnRequest {
  std::filesystem::path config;
  std::filesystem::path out;
  std::optional<std::uint64_t> seed;  // overrides the config's seed
  std::optional<int> robots;          // overrides the config's robots
  bool resume = false;
  BackendOverride backend = {};        // overrides the config's backend (eval/backend.hpp)
  std::optional<std::filesystem::path> gait;  // replaces the task's `gait` setting
};

struct LearnSummary {
  std::filesystem::path result_file;
  double score = 0;  // the recommendation's score over the final trials
  std::string score_unit;
  std::int64_t iterations = 0;
  std::int64_t trials = 0;  // every trial, the final evaluation's included
  double robot_seconds = 0;
};

// What a caller adds to a run without changing what it learns or logs.
struct LearningHooks {
  // With the threads backend, the trials run on the pool's robots (shared with the layers
  // learning beside this one) instead of robots of the run's own; the results are the same.
  RobotPool* pool = nullptr;
  // Told where the run is after every iteration (the live page); never changes a result.
  LearningObserver* observer = nullptr;
  // Before each iteration line: "layer 2/3 'acquisition', " in a stack.
  std::string label;
  // For a task that re-opens lower-layer parameters (task.reopen), split the learned joint policy
  // into parts/own.yaml and parts/SETTING.yaml before result.yaml is written (`laylearn learn`;
  // a stack writes its own parts, docs/layered-learning.md).
  bool reopened_parts = false;
};

// The config of `request`: its file read and the request's overrides applied and checked
// (InputError naming the flag for a bad one).
LearnConfig resolve_learn_request(const LearnRequest& request);

// Runs (or resumes) the learning run of `request`, writing progress lines to `progress`.
// Bad input of any kind is an InputError thrown before the output directory is created or
// changed (the observer's check included). Files written: docs/run-directory.md.
LearnSummary run_learning(const LearnRequest& request, std::ostream& progress,
                          LearningObserver* observer = nullptr);

// The same for a config already read (a stack of layers builds each layer's config itself);
// `config.seed` and `config.robots` are used as they are, and the observer's check is the
// caller's to make.
LearnSummary run_learning(const LearnConfig& config, const std::filesystem::path& out, bool resume,
                          std::ostream& progress, const LearningHooks& hooks = {});

}  // namespace laylearn
