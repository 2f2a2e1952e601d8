// Learners by name: the `learner:` node of a config names one and holds its settings.
#pragma once

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "core/config_node.hpp"
#include "core/parameter_space.hpp"
#include "core/seed.hpp"
#include "learn/learner.hpp"

namespace laylearn {

// Builds the learner `learner_node.name` with the node's settings; `seed` is the learner's own
// random stream. Unknown names, unknown keys and bad settings are InputErrors.
std::unique_ptr<Learner> make_learner(const ConfigNode& learner_node, const ParameterSpace& space,
                                      Seed seed);
std::vector<std::string> learner_names();

// Builds a learner from its config node (name and settings), the space and its seed.
using LearnerFactory =
    std::function<std::unique_ptr<Learner>(const ConfigNode& learner_node,
                                           const ParameterSpace& space, Seed seed)>;
// Adds a learner under `name` beside the shipped ones, for programs built on the library
// (examples/custom-layer/, docs/library.md): configs name it in `learner:` like any other.
// Register before running anything that reads configs; registration is thread-safe. Throws
// std::invalid_argument for an empty name, an empty factory or a name already taken.
void register_learner(const std::string& name, LearnerFactory factory);

// The factories the registry lists (one per learner).
std::unique_ptr<Learner> make_policy_gradient(const ConfigNode& node, const ParameterSpace& space,
                                              Seed seed);

}  // namespace laylearn
