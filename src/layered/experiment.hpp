// The experiment file of a stack of layers (docs/layered-learning.md): top-level `seed`,
// `robots` and `layers`, each layer a learn config's settings plus `name` and `uses`.
#pragma once

#include <yaml-cpp/yaml.h>

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "layered/layer.hpp"

namespace laylearn {

struct Experiment {
  std::filesystem::path file;
  std::uint64_t seed = 1;
  int robots = 1;
  std::vector<Layer> layers;  // in training order: every layer after those it uses
};

// Reads the file and checks the graph: unique layer names usable as folder names, `uses:` naming
// layers of the file, a task that accepts each use, no cycle. The order is the file's, except that
// a layer listed before one it uses is moved after it. Every problem is an InputError naming the
// file, key and line. Tasks and learners are only looked up, not built (check_experiment does).
Experiment read_experiment(const std::filesystem::path& file);

// Builds every layer's learner and task before any work, each upper task with a stand-in for
// every lower result (the lower layer's initial policy, in the result format, in a temporary
// folder removed afterwards), so a task that cannot take what it will be given is refused now.
// Returns the resolved experiment config (every default filled in): what experiment.yaml holds.
YAML::Node check_experiment(const Experiment& experiment);

}  // namespace laylearn
