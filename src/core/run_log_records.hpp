// The records of a learning run's logs (docs/run-directory.md), one type per line kind, written
// and read by the same code: runs/learning_run writes them, and --resume (runs/run_logs), the
// reports (report/run_reader) and comparisons (compare/comparison_measure) read them back here,
// so each key is named in one place. Objects keyed by parameter names (base, values, next_base,
// increments, bounds) are kept as ordered JSON in the order they were written: the parameter
// space's order, which the writer gives them.
#pragma once

#include <nlohmann/json.hpp>

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "core/task.hpp"

namespace laylearn {

// One trial's outcome as the logs hold it: {"value", "robot_seconds", "detail"}. JSON writes NaN
// as null, which reads back as NaN.
struct LoggedTrial {
  double value = 0;
  double robot_seconds = 0;
  nlohmann::ordered_json detail = nlohmann::ordered_json::object();

  static LoggedTrial of(const TrialOutcome& t);
  void write_into(nlohmann::ordered_json& j) const;  // appends the three keys
  static LoggedTrial read(const nlohmann::ordered_json& j, const std::string& where);
};

// One policy of an iteration: {"values", <the learner's annotations>..., "score", "trials"}.
struct LoggedPolicy {
  nlohmann::ordered_json values;                                          // {parameter: value}
  nlohmann::ordered_json annotations = nlohmann::ordered_json::object();  // e.g. a perturbation
  double score = 0;
  std::vector<LoggedTrial> trials;
};

// A line of iterations.jsonl: everything needed to recompute the learner's update from the log
// alone. Keys: "iteration", "learner", "base", "increments", "bounds", <the learner's settings>...,
// "policies", "next_base".
struct IterationRecord {
  std::int64_t iteration = 0;
  std::string learner;
  nlohmann::ordered_json base, increments, bounds;
  nlohmann::ordered_json settings = nlohmann::ordered_json::object();
  std::vector<LoggedPolicy> policies;
  nlohmann::ordered_json next_base;

  nlohmann::ordered_json to_json() const;
  // Reads one line; `where` is "FILE:N". A line that is not such a record is an InputError at
  // `where` naming the key that is missing or wrong.
  static IterationRecord parse(std::string_view line, const std::string& where);
  static IterationRecord from_json(const nlohmann::ordered_json& j, const std::string& where);

  std::int64_t trials() const;  // of every policy
  // Adds the iteration's robot time to `total` as the run sums it: each policy's trials summed in
  // trial order, then each policy's sum added to `total` in log order (so the readers' totals
  // are the checkpoint's to the last bit).
  void add_robot_seconds(double& total) const;
  // The policy whose values are the base policy's, if it was evaluated.
  const LoggedPolicy* base_policy() const;
};

// A line of trials.jsonl: {"iteration" (a number, or "final" for the final evaluation),
// "policy", "trial", "value", "robot_seconds", "detail"}.
struct TrialRecord {
  std::optional<std::int64_t> iteration;  // none: the final evaluation
  std::int64_t policy = 0;
  std::int64_t trial = 0;
  LoggedTrial outcome;

  bool final() const { return !iteration.has_value(); }
  nlohmann::ordered_json to_json() const;
  static TrialRecord parse(std::string_view line, const std::string& where);
  static TrialRecord from_json(const nlohmann::ordered_json& j, const std::string& where);
};

// Every whole line of a log file read as a Record (IterationRecord or TrialRecord) by the one rule
// of core/jsonl_log.hpp (a torn last line is not data); each line's problem is an InputError at
// "FILE:N". A file that cannot be read is an InputError too.
template <class Record>
std::vector<Record> read_log_records(const std::filesystem::path& file);

}  // namespace laylearn
