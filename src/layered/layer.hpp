// One layer of a stack (facts section 1: L_i = (F_i, O_i, T_i, M_i, h_i)): its learning run's
// config (T_i is the task, M_i the learner, O_i the space) and the lower layers whose frozen
// results it is built with (F_i: what it is given), each handed to one task setting.
#pragma once

#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "runs/learn_config.hpp"

namespace laylearn {

// `uses: [gait]` or `uses: [{layer: gait, as: gait}]`: the lower layer `layer`'s result.yaml is
// written into the task setting `setting` (a TaskInput of the task registry).
struct LayerUse {
  std::string layer;
  std::string setting;
};

// `reopen: [{layer: gait, parameters: [front_body_height, ...]}]`: parameters of a used lower
// layer's result that this layer learns together with its own (overlapping layered learning,
// docs/layered-learning.md). Each parameter keeps the lower layer's unit; its increment and bounds
// are the lower layer's unless given (`{name, increment, lower, upper}`); `initial` is unused: a
// re-opened parameter starts from the lower layer's learned value.
struct LayerReopen {
  std::string layer;
  std::string setting;  // the task setting the lower result goes to (the use's)
  std::vector<Dimension> parameters;
};

struct Layer {
  std::string name;
  LearnConfig config;  // seed and robots are the stack's; config.task holds no input settings
  std::vector<LayerUse> uses;
  std::vector<LayerReopen> reopen;
};

// The layer's learn config with each used lower layer's result file written into its task
// setting. `results` maps layer names to their result files. The task node returned is a deep
// copy of the layer's: the experiment's tree is left as it is, and each call's config is its own
// (two layers' configs, or one layer's for two lower results, never share YAML memory).
// A layer that re-opens lower parameters gets the joint space (its own dimensions, then one
// "SETTING.PARAMETER" per re-opened parameter starting from the lower result's value, clamped
// into its bounds) and the task's `reopen:` setting (tasks/reopened_task.hpp).
LearnConfig with_inputs(const Layer& layer,
                        const std::map<std::string, std::filesystem::path>& results);

}  // namespace laylearn
