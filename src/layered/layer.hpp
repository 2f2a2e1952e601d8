// One layer of a stack (facts section 1: L_i = (F_i, O_i, T_i, M_i, h_i)): its learning run's
// config (T_i is the task, M_i the learner, O_i the space) and the lower layers whose frozen
// results it is built with (F_i: what it is given), each handed to one task setting.
#pragma once

#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "layered/learn_config.hpp"

namespace laylearn {

// `uses: [gait]` or `uses: [{layer: gait, as: gait}]`: the lower layer `layer`'s result.yaml is
// written into the task setting `setting` (a TaskInput of the task registry).
struct LayerUse {
  std::string layer;
  std::string setting;
};

struct Layer {
  std::string name;
  LearnConfig config;  // seed and robots are the stack's; config.task holds no input settings
  std::vector<LayerUse> uses;
};

// The layer's learn config with each used lower layer's result file written into its task
// setting. `results` maps layer names to their result files. The experiment's YAML tree is
// shared, so this changes the setting in place: call it again to hand over another file.
LearnConfig with_inputs(const Layer& layer,
                        const std::map<std::string, std::filesystem::path>& results);

}  // namespace laylearn
