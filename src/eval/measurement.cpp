#include "eval/measurement.hpp"

#include <algorithm>
#include <stdexcept>

namespace laylearn {

std::vector<EvalJob> fresh_trial_jobs(const Policy& policy, int trials, int block,
                                      const Seed& base) {
  if (trials < 1 || block < 1) throw std::invalid_argument("fresh_trial_jobs: trials, block >= 1");
  std::vector<EvalJob> jobs;
  for (int left = trials, j = 0; left > 0; left -= block, ++j) {
    jobs.push_back({policy, std::min(block, left), base.child(static_cast<std::uint64_t>(j))});
  }
  return jobs;
}

MeasuringRobots::MeasuringRobots(const Task& t, const BackendConfig& b, const ConfigNode& task_node,
                                 const std::filesystem::path& config_dir, int robots,
                                 std::ostream* notes)
    : evaluator(make_evaluator(b, t, task_node, t.space(), config_dir, robots, notes)) {}

std::vector<EvalResult> MeasuringRobots::measure(std::span<const EvalJob> jobs,
                                                 const JobTrialCallback& on_trial) {
  return evaluator->evaluate(jobs, on_trial ? on_trial
                                            : [](std::size_t, int, const TrialOutcome&) {});
}

std::vector<TrialOutcome> all_trials(std::span<const EvalResult> results) {
  std::vector<TrialOutcome> out;
  for (const EvalResult& r : results) out.insert(out.end(), r.trials.begin(), r.trials.end());
  return out;
}

double robot_seconds(std::span<const EvalResult> results) {
  double s = 0;
  for (const EvalResult& r : results) s += r.robot_seconds;
  return s;
}

}  // namespace laylearn
