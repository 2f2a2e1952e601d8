#include "live/live_trace.hpp"

#include "core/atomic_file.hpp"
#include "core/seed.hpp"
#include "eval/evaluator.hpp"
#include "report/replay.hpp"
#include "report/trace.hpp"
#include "tasks/ball_acquisition.hpp"
#include "tasks/gait_traversal.hpp"
#include "tasks/task_registry.hpp"

namespace laylearn {

bool task_records_traces(const ConfigNode& task) {
  // A task that re-opens lower parameters builds its robots per lower policy: it keeps no traces.
  if (task.has("reopen")) return false;
  const std::string name = task.at("name").as_string();
  return name == "ball_acquisition" || name == "gait_traversal";
}

LiveTracer::LiveTracer(const LearnConfig& config)
    : config_(config), task_(make_task(config.task, config.space, config.dir())) {
  if (auto* a = dynamic_cast<BallAcquisition*>(task_.get())) {
    a->set_tracing(true);
  } else if (auto* g = dynamic_cast<GaitTraversalTask*>(task_.get())) {
    g->set_tracing(true);
  } else {
    throw std::logic_error("live trace: task " + task_->name() + " records no traces");
  }
  // One robot of its own: the traced trial never waits for, or takes, a learning robot.
  evaluator_ = std::make_unique<ThreadEvaluator>(*task_, 1);
}

LiveTracer::~LiveTracer() = default;

LiveTrace LiveTracer::run(const Policy& base, std::int64_t iterations,
                          const std::filesystem::path& trace_file) {
  // A child of the layer's seed no learning trial uses (those are children of iteration numbers
  // and "final"): the traced trial is a fresh one.
  const Seed seed = Seed(config_.seed)
                        .child(config_.layer)
                        .child("live-trace")
                        .child(static_cast<std::uint64_t>(iterations));
  const EvalJob job{base, 1, seed};
  const EvalResult r =
      evaluator_->evaluate(std::span(&job, 1), [](std::size_t, int, const TrialOutcome&) {})[0];
  int next_trial = 0;
  std::string text;
  if (const auto* a = dynamic_cast<const BallAcquisition*>(task_.get())) {
    text = a->traces().take_numbered(seed.value(), next_trial);
  } else {
    text = dynamic_cast<const GaitTraversalTask&>(*task_).traces().take_numbered(seed.value(),
                                                                             next_trial);
  }
  write_file_atomically(trace_file, text);
  ++traced_;
  traced_robot_seconds_ += r.robot_seconds;
  const std::string title = config_.layer + ": base after iteration " + std::to_string(iterations);
  return LiveTrace{.replay = replay_data(read_traces({trace_file}), title),
                   .after_iteration = iterations,
                   .robot_seconds = r.robot_seconds,
                   .traced = traced_,
                   .traced_robot_seconds = traced_robot_seconds_,
                   .value = r.trials.empty() ? r.score : r.trials.front().value};
}

}  // namespace laylearn
