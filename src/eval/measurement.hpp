// Measuring a policy on fresh trials (docs/evaluator.md, "Measuring"): the one way every command
// that measures (acquisition evaluate, gait traverse, compare, reproduce) splits its trials into
// seeded evaluations and runs them through the backend the user chose.
#pragma once

#include <cstdint>
#include <filesystem>
#include <memory>
#include <ostream>
#include <span>
#include <vector>

#include "core/config_node.hpp"
#include "core/parameter_space.hpp"
#include "core/seed.hpp"
#include "core/task.hpp"
#include "eval/backend.hpp"
#include "eval/evaluator.hpp"

namespace laylearn {

// `trials` fresh trials of `policy` as evaluations of `block` trials (the last may be shorter),
// evaluation j seeded base.child(j). The split depends on nothing else, so the trials are the
// same for any number of robots and any backend. trials >= 1, block >= 1.
std::vector<EvalJob> fresh_trial_jobs(const Policy& policy, int trials, int block,
                                      const Seed& base);

// The robots that measure `task`: the backend's evaluator (threads in this process, robot
// processes or MPI ranks: eval/backend.hpp), the task rebuilt from `task_node` where robots are
// processes. `notes` receives what the backend says (the command it starts, restarts).
struct MeasuringRobots {
  std::unique_ptr<Evaluator> evaluator;

  MeasuringRobots(const Task& task, const BackendConfig& backend, const ConfigNode& task_node,
                  const std::filesystem::path& config_dir, int robots, std::ostream* notes);
  // Results in job order; on_trial as Evaluator::evaluate (may be empty).
  std::vector<EvalResult> measure(std::span<const EvalJob> jobs, const JobTrialCallback& on_trial);
};

// Every trial of `results`, in job order, then trial order.
std::vector<TrialOutcome> all_trials(std::span<const EvalResult> results);
// Robot time summed over the results, in job order.
double robot_seconds(std::span<const EvalResult> results);

}  // namespace laylearn
