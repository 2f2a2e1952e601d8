// What a learning run tells someone watching it (the live page, issue 24 item 4), through an
// interface here so that layered/ depends on nothing above it: the watcher (src/live/) links
// layered/ and report/, never the other way. A watcher sees copies and const references only:
// nothing it does can change what is learned or logged.
#pragma once

#include <cstdint>
#include <filesystem>
#include <optional>
#include <span>
#include <string>

#include "core/parameter_space.hpp"
#include "runs/learn_config.hpp"

namespace laylearn {

struct LearningProgress {
  std::filesystem::path dir;  // the run directory
  std::string label;          // "layer 2/3 'acquisition'" in a stack, "" alone
  std::int64_t iterations = 0;
  std::optional<std::int64_t> iterations_budget;
  std::int64_t trials = 0;                       // learning trials finished
  std::optional<std::int64_t> trials_planned;    // learning trials (planned_learning_trials)
  std::int64_t final_trials = 0;                 // of the final evaluation
  double robot_seconds = 0;  // of the trials above, and of the final ones once finished
  double elapsed_seconds = 0;                    // wall time of this process's part of the run
  std::optional<double> eta_seconds;
  std::optional<double> best_score;
  bool finished = false;            // result.yaml written (final trials included above)
};

// The layers of a stack that learn at the same time call one observer from their own threads:
// an observer shared by them locks what it keeps.
class LearningObserver {
 public:
  virtual ~LearningObserver() = default;
  // Before any directory is created or changed, with the config of every run to come (one for
  // `learn`, a stack's layers); may refuse with an InputError.
  virtual void check(std::span<const LearnConfig* const> runs) { (void)runs; }
  // The run directory is set up (config and checkpoint on disk, a resume's logs cut back);
  // `base` is the policy the next iteration starts from.
  virtual void started(const LearnConfig& config, const LearningProgress& p, const Policy& base) {
    (void)config, (void)p, (void)base;
  }
  // After each iteration, once its checkpoint is written; `base` is the new base policy.
  virtual void iterated(const LearnConfig& config, const LearningProgress& p, const Policy& base) {
    (void)config, (void)p, (void)base;
  }
  // After result.yaml is written; `learned` is the learned policy.
  virtual void finished(const LearnConfig& config, const LearningProgress& p,
                        const Policy& learned) {
    (void)config, (void)p, (void)learned;
  }
};

}  // namespace laylearn
