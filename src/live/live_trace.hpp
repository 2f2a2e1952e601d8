// The live trace (--live-trace): after an iteration, one extra trial of the current base policy,
// traced, on a seed of its own (the layer's seed, child "live-trace", child the iteration), on a
// robot of its own in this process. It is never logged in trials.jsonl and never told to the
// learner, so what is learned is the same with it and without; its robot time is counted apart.
// Tasks that record traces: ball_acquisition and gait_traversal, on the threads backend.
#pragma once

#include <cstdint>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>

#include "core/parameter_space.hpp"
#include "runs/learn_config.hpp"
#include "report/live_page.hpp"

namespace laylearn {

class Evaluator;
class Task;

// Whether trials of the task of this node can be traced (not when it re-opens lower parameters).
bool task_records_traces(const ConfigNode& task);

class LiveTracer {
 public:
  // For a config whose task records traces (task_records_traces). Builds its own task and one
  // robot.
  explicit LiveTracer(const LearnConfig& config);
  ~LiveTracer();

  // Runs the traced trial of `base` after `iterations` iterations, writes its trace to
  // `trace_file` (atomically: `laylearn replay` and `report --replay` read it) and returns what
  // the page shows.
  LiveTrace run(const Policy& base, std::int64_t iterations,
                            const std::filesystem::path& trace_file);

 private:
  LearnConfig config_;
  std::unique_ptr<Task> task_;
  std::unique_ptr<Evaluator> evaluator_;
  std::int64_t traced_ = 0;
  double traced_robot_seconds_ = 0;
};

}  // namespace laylearn
