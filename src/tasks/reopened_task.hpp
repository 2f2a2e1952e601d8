// A task whose policy also holds some parameters of the lower-layer results it is handed:
// overlapping layered learning's partial concurrent form (MacAlpine & Stone 2018; `reopen:`,
// docs/layered-learning.md). The task node is the inner task's, plus
//   reopen: {SETTING: [PARAMETER, ...], ...}
// where SETTING is one of the task's inputs (task_registry.hpp: `gait` of ball_acquisition) and
// each PARAMETER a parameter of the lower policy it holds. The layer's space holds the task's own
// parameters and one dimension "SETTING.PARAMETER" (reopened_dimension) for each re-opened one.
// A trial of policy p runs the inner task on p's own parameters, handed the lower policy with
// the re-opened parameters set to p's values: the same trial the inner task runs when it is
// given that lower policy from the start.
// With `hold: POLICY` (a policy file or inline map of the task's own parameters) the space holds
// the re-opened dimensions only and every trial runs the inner task on the held policy: previous
// learned layer refinement (a lower layer's parameters re-optimised in the task of a layer above,
// that layer's learned policy fixed). parts/own.yaml is then the held policy.
#pragma once

#include <filesystem>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "core/config_node.hpp"
#include "core/parameter_space.hpp"
#include "core/task.hpp"

namespace laylearn {

// "gait.front_body_height": where re-opened parameter PARAMETER of setting SETTING sits in the
// layer's space.
std::string reopened_dimension(const std::string& setting, const std::string& parameter);

struct ReopenedParameter {
  std::string setting;    // the task setting that holds the lower policy
  std::string parameter;  // the lower policy's parameter
  std::size_t index = 0;  // its dimension in the layer's space
};

// Builds the task of `node` (which has a `reopen:` key) with `inner`, the factory of the task the
// node names. Everything is checked now, each problem an InputError naming the key: `reopen:`
// names input settings of the task that the node sets, parameters of their lower policies, each
// once; the space has a dimension for each and at least one of the task's own (none with
// `hold:`, which then gives them all); and the inner
// task accepts the lower policies with the re-opened parameters at their lower and at their
// upper bounds, so no trial can be refused later.
std::unique_ptr<Task> make_reopened_task(const ConfigNode& node, const ParameterSpace& space,
                                         const std::filesystem::path& config_dir,
                                         const std::vector<std::string>& input_settings,
                                         const TaskFactory& inner);

// A joint policy of such a task split into what it is made of: the task's own parameters (in the
// space's order, the re-opened dimensions left out) and, for each re-opened setting, the lower
// policy the task is handed with the re-opened parameters at the joint policy's values (the
// refined lower policy, its parameters in the lower policy's own order). `laylearn learn` writes
// them beside result.yaml as parts/ (docs/layered-learning.md); `node` is a task node with
// `reopen:` that make_reopened_task accepted.
struct ReopenedSplit {
  struct Lower {
    std::string setting;
    std::string file;  // the lower policy file the task read; empty when written inline
    std::vector<std::pair<std::string, double>> policy;
  };
  ParameterSpace own_space;
  Policy own;
  std::vector<Lower> lowers;  // in the order of `reopen:`
};
ReopenedSplit split_reopened_policy(const ConfigNode& node, const ParameterSpace& space,
                                    const Policy& joint, const std::filesystem::path& config_dir);

}  // namespace laylearn
