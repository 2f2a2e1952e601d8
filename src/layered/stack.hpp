// A stack of layers trained bottom-up (layered learning, facts section 1): each layer is one
// learning run (run_learning) in DIR/layers/<name>/; a finished layer is frozen (its result.yaml
// is written once, made read-only and fingerprinted in the manifest) and handed to the layers
// that use it. Files and resume: docs/layered-learning.md.
#pragma once

#include <cstdint>
#include <filesystem>
#include <optional>
#include <ostream>
#include <string>
#include <vector>

#include "eval/backend.hpp"
#include "layered/experiment.hpp"
#include "layered/manifest.hpp"

namespace laylearn {

class LearningObserver;

struct StackRequest {
  std::filesystem::path config;  // the experiment file
  std::filesystem::path out;
  std::optional<std::uint64_t> seed;  // overrides the experiment's seed
  std::optional<int> robots;          // overrides the experiment's robots
  bool resume = false;
  BackendOverride backend = {};  // over the experiment's backend (eval/backend.hpp)
  // With `resume`: re-learn the layers the experiment given now makes stale (a changed layer and
  // every layer above it) instead of refusing (docs/layered-learning.md, "Stale layers").
  bool relearn_stale = false;
};

struct StackResume {
  bool resume = false;
  bool relearn_stale = false;
};

struct StackLayerSummary {
  std::string name;
  std::filesystem::path result_file;
  std::string result_sha256;
  bool learned_now = false;  // false: it was finished (frozen) before this call
};

struct StackSummary {
  std::filesystem::path dir;
  std::vector<StackLayerSummary> layers;
};

// The files of a stack's directory.
struct StackDirectory {
  std::filesystem::path root;
  std::filesystem::path experiment() const { return root / "experiment.yaml"; }
  std::filesystem::path manifest() const { return root / "manifest.json"; }
  std::filesystem::path layer(const std::string& name) const { return root / "layers" / name; }
};

// Runs (or resumes) the stack. Every bad input (the experiment file, its graph, any layer's task,
// space or learner, a --resume that does not fit) is an InputError thrown before the output
// directory is created or changed.
// An observer is asked to check every layer's config first and is then told about every
// layer's iterations (from the layers' threads when layers learn at the same time).
StackSummary run_stack(const StackRequest& request, std::ostream& progress,
                       LearningObserver* observer = nullptr);
// The same for an experiment already read (and its overrides applied): `reproduce` builds one
// stack of three gait/acquisition pairs from one experiment file.
StackSummary run_stack(const Experiment& experiment, const std::filesystem::path& out, bool resume,
                       std::ostream& progress, LearningObserver* observer = nullptr);
StackSummary run_stack(const Experiment& experiment, const std::filesystem::path& out,
                       StackResume how, std::ostream& progress,
                       LearningObserver* observer = nullptr);

// The experiment read with the request's overrides applied.
Experiment read_experiment(const StackRequest& request);

}  // namespace laylearn
