// The files of a run directory (docs/run-directory.md) and the checks made before touching it.
#pragma once

#include <yaml-cpp/yaml.h>

#include <filesystem>

#include "layered/checkpoint.hpp"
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

// For --resume: the saved config must equal `resolved` (robots aside), the run must be
// unfinished, the checkpoint must be whole and fit the logs and the learner. On success the
// learner holds the checkpoint's state. Nothing is changed on disk. InputError otherwise.
Checkpoint check_resumable_run(const RunDirectory& dir, const YAML::Node& resolved,
                               const std::string& layer, Learner& learner);

// Cuts both logs back to the checkpoint's lengths (the trials of an unfinished iteration go).
void truncate_logs(const RunDirectory& dir, const Checkpoint& c);

}  // namespace laylearn
