// The files of a run directory (docs/run-directory.md) and the checks made before touching it.
#pragma once

#include <yaml-cpp/yaml.h>

#include <filesystem>

#include "runs/checkpoint.hpp"
#include "learn/learner.hpp"

namespace laylearn {

struct RunDirectory {
  std::filesystem::path root;
  std::filesystem::path config() const { return root / "config.yaml"; }
  std::filesystem::path checkpoint() const { return root / "checkpoint.json"; }
  std::filesystem::path iterations() const { return root / "iterations.jsonl"; }
  std::filesystem::path trials() const { return root / "trials.jsonl"; }
  std::filesystem::path timings() const { return root / "timings.jsonl"; }
  std::filesystem::path result() const { return root / "result.yaml"; }
};

// For a new run: `root` must not exist or be an empty directory (never overwrite a run).
void check_new_run_directory(const RunDirectory& dir);

// A run stopped before its first checkpoint (killed in its first milliseconds) leaves a folder
// holding only config.yaml or config.yaml.tmp, perhaps with checkpoint.json.tmp: nothing was
// learned. True if `root` holds one of those files and nothing else; a fresh start or --resume
// takes such a folder over (remove_unstarted_run) and starts the run afresh.
bool holds_only_unstarted_run(const RunDirectory& dir);
void remove_unstarted_run(const RunDirectory& dir);

// For --resume: the saved config must equal `resolved` (robots aside), the run must be
// unfinished, the checkpoint must be whole, unchanged since it was written (its digest), of this
// layer and learner, and agree with the logs: each log's prefix it vouches for must have the
// recorded SHA-256, and what those prefixes hold (iterations, trials, robot time, best score,
// the last next_base) must be what the checkpoint says. `learner` is fresh (its state is the one
// a run starts from); on success it holds the checkpoint's state. Nothing is changed on disk.
// InputError naming the file and what differs otherwise.
// Task settings in `input_settings` (lower results a stack hands over) may name other paths.
Checkpoint check_resumable_run(const RunDirectory& dir, const YAML::Node& resolved,
                               const std::string& layer, const ParameterSpace& space,
                               Learner& learner, const std::vector<std::string>& input_settings);

// After a resume's checks: when the lower results of `input_settings` now lie elsewhere (the
// stack was moved or copied), config.yaml is rewritten to name them there. Returns the settings
// changed.
std::vector<std::string> update_moved_inputs(const RunDirectory& dir, const YAML::Node& resolved,
                                             const std::vector<std::string>& input_settings);

// Cuts every log back to the length the checkpoint vouches for (the trials of an unfinished
// iteration go, and a torn last line with them); a log the checkpoint does not measure (the
// timings of a format-1 checkpoint) loses only a torn last line (cut_torn_last_line).
void truncate_logs(const RunDirectory& dir, const Checkpoint& c);

}  // namespace laylearn
