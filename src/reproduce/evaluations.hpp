// The fresh evaluations of `laylearn reproduce` (docs/reproduce.md): which policies are run on
// which gait, on which seeded trials, and DIR/evaluations.jsonl, the log that lets --resume skip
// those already finished.
#pragma once

#include <nlohmann/json.hpp>

#include <cstdint>
#include <filesystem>
#include <functional>
#include <map>
#include <memory>
#include <ostream>
#include <string>
#include <vector>

#include "core/parameter_space.hpp"
#include "core/seed.hpp"
#include "core/config_node.hpp"
#include "core/task.hpp"
#include "eval/backend.hpp"
#include "eval/evaluator.hpp"
#include "compare/comparison_measure.hpp"
#include "reproduce/plan.hpp"

namespace laylearn {

enum class EvaluationKind {
  speed,        // gait traversals of a gait (the policy is the gait)
  acquisition,  // ball-acquisition trials of a policy on a gait
  trace,        // the same, traced for replay.html
};
std::string to_string(EvaluationKind k);

struct PlannedEvaluation {
  std::string id;  // the role that first asked for it, e.g. "best/A/r0"
  EvaluationKind kind = EvaluationKind::acquisition;
  std::string gait;       // the gait walked on: "initial", "A", "B" or "C"
  std::string policy_of;  // whose policy: "initial gait", "gait A", "initial", "best A", ...
  nlohmann::ordered_json policy;  // {name: value}
  Policy values;
  int trial_set = 0;  // acquisition: which seeded set of trials (trial k is the same for all)
  int trials = 0;

  // The keys of its log line that say what it was (the results follow them).
  nlohmann::ordered_json spec() const;
};

// One point of gait A's Fig. 5 curve: the base policy before iteration `iteration` (the learned
// policy after the last), the learning trials and robot time spent before it, its evaluation.
struct CurveStep {
  long iteration = 0;
  long learning_trials = 0;
  double learning_robot_seconds = 0;
  std::size_t evaluation = 0;
};

struct EvaluationPlan {
  std::vector<PlannedEvaluation> evaluations;  // in the order they run and are logged
  std::map<std::string, std::size_t> roles;    // "speed/A", "initial/A/r0", "cross/A/B", ...
  std::vector<CurveStep> curve;                // gait A

  // Adds the evaluation under `role`; an evaluation identical to one already planned (same kind,
  // gait, policy, trial set and trials: the same trials, so the same result) is not run twice.
  std::size_t add(const std::string& role, PlannedEvaluation e);
  const PlannedEvaluation& at(const std::string& role) const;
};

// What the finished stack learned, read from its layers.
struct StackResults {
  ParameterSpace gait_space, acquisition_space;
  std::map<std::string, Policy> gait, best;  // each gait's learned gait and acquisition policy
  RunTrace curve_a;                          // gait A's acquisition bases, iteration by iteration
};

EvaluationPlan plan_evaluations(const EvaluationSizes& sizes, const StackResults& results);

// The seeds of every evaluation: Seed(S).child("reproduce"), then "speed" and the evaluation's
// job index (3 traversals a job), or "trials", the trial set and the job index (12 trials a job).
// None depends on the robots, and none is a seed learning drew from.
std::vector<EvalJob> evaluation_jobs(const PlannedEvaluation& e, std::uint64_t seed);

// DIR/evaluations.jsonl: one line per finished evaluation, in plan order.
class EvaluationLog {
 public:
  // Opens the log, creating it when missing. The lines on disk must be the plan's first
  // evaluations (a torn last line, from a kill while writing, is cut off); InputError otherwise.
  EvaluationLog(const std::filesystem::path& file, const EvaluationPlan& plan);
  std::size_t done() const { return lines_.size(); }
  const std::vector<nlohmann::ordered_json>& lines() const { return lines_; }
  void append(const nlohmann::ordered_json& line);

 private:
  std::filesystem::path file_;
  std::vector<nlohmann::ordered_json> lines_;
};

// The task an evaluation runs on (made from the stack's layers), with the config node and folder
// it was made from (robot processes build it again from them).
struct EvaluationTask {
  std::unique_ptr<Task> task;
  ConfigNode node;
  std::filesystem::path dir;
};
using EvaluationTaskMaker =
    std::function<EvaluationTask(EvaluationKind kind, const std::string& gait)>;
// For trace evaluations: writes the traces of the evaluation's jobs (JSONL, in job order) and
// returns the trace file's path relative to DIR.
using TraceWriter = std::function<std::string(const Task& task, const std::vector<Seed>& jobs)>;

// Runs every evaluation the log does not hold yet, in plan order, consecutive evaluations on the
// same task as one batch on `robots` robots of `backend` (eval/measurement.hpp); each line is
// appended as soon as it and all before it are finished. Traced evaluations run in this process
// whatever the backend (a robot process keeps no trace it could send): a progress line says so.
// Wall-clock seconds per evaluation go to `timings` (a separate JSONL file).
void run_evaluations(const EvaluationPlan& plan, std::uint64_t seed, int robots,
                     const BackendConfig& backend,
                     const EvaluationTaskMaker& make_task, const TraceWriter& write_traces,
                     EvaluationLog& log, const std::filesystem::path& timings,
                     std::ostream& progress);

}  // namespace laylearn
