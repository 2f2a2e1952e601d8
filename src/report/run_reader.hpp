// Reading what learning left on disk (docs/run-directory.md, docs/layered-learning.md) into the
// numbers a report shows. Reads files only: a stack directory (manifest.json) or the directory of
// one `laylearn learn` run.
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "core/stats.hpp"

namespace laylearn {

struct PolicyRow {
  std::string name, unit;
  double initial = 0;
  std::optional<double> final_value;  // none while the layer has no result
};

// One point of a learning curve: the iteration's base policy's score when the base was among the
// evaluated policies (the paper's include-base batches), else the mean of the batch.
struct CurvePoint {
  long iteration = 0;  // 0-based, as logged
  double score = 0;
  std::string source;  // "base" or "batch mean"
  long trials = 0;     // trials behind the score
  std::optional<Interval> ci95;
};

struct ScoreEstimate {
  double value = 0;
  long trials = 0;
  std::optional<Interval> ci95;
};

// A yes/no outcome the task records with every trial (a boolean in the trial's detail: "fell",
// "timed_out", "ball_under_robot", ...), counted over the learning trials and the final ones.
struct OutcomeCount {
  std::string name;
  long learning = 0, learning_trials = 0;
  long final_count = 0, final_trials = 0;
};

struct LayerReport {
  std::string name, status;  // status: pending, running or finished
  std::filesystem::path dir;
  std::string task, learner, score_unit;
  std::vector<std::string> uses;  // "setting <- layer"
  // Lower-layer parameters the layer learned with its own (task.reopen): "setting.parameter",
  // as its space names them (docs/layered-learning.md, "Overlapping layers").
  std::vector<std::string> reopened;
  // With task.hold (a refinement): the layer's own parameters were held at this policy file's
  // values and only the re-opened ones learned.
  std::string held;
  // With task.concurrent: for each setting, "SETTING: one trial per N, weight W".
  std::vector<std::string> concurrent;
  // In a stack, each lower layer's result as this layer refined it (parts/<lower>.yaml), measured
  // in the lower layer's task on the trials of its final evaluation, beside its own result's score.
  struct Refined {
    std::string layer, score_unit;
    double score = 0, score_of_the_original = 0;
    long trials = 0;
  };
  std::vector<Refined> refined;
  bool binary = false;            // every trial value 0 or 1: success rates, Wilson intervals
  std::vector<PolicyRow> policy;
  std::optional<ScoreEstimate> final_score;  // the final evaluation of the learned policy
  long iterations = 0, trials = 0;           // trials of the whole run, final ones included
  double robot_seconds = 0;
  std::vector<CurvePoint> curve;
  std::vector<OutcomeCount> outcomes;  // by name
  std::vector<std::filesystem::path> traces;  // traces.jsonl and traces/*.jsonl of the layer
};

struct RunReport {
  std::filesystem::path dir;
  std::string kind;  // "stack" or "learn"
  std::optional<long long> seed;
  std::vector<LayerReport> layers;  // in training order
};

// Throws InputError for a directory that is not a run, or a file in it that cannot be read.
RunReport read_run(const std::filesystem::path& dir);
LayerReport read_layer(const std::filesystem::path& layer_dir, const std::string& name,
                       const std::string& status);

}  // namespace laylearn
