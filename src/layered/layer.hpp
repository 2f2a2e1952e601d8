// One layer of a stack (facts section 1: L_i = (F_i, O_i, T_i, M_i, h_i)): its learning run's
// config (T_i is the task, M_i the learner, O_i the space) and the lower layers whose frozen
// results it is built with (F_i: what it is given), each handed to one task setting.
#pragma once

#include <filesystem>
#include <map>
#include <optional>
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

// `refine: {layer: gait, in: acquisition, parameters: [...]}`: a layer that re-optimises named
// parameters of a lower layer (`layer`) in the task of a layer above it (`in`), that layer's
// learned policy held fixed (previous learned layer refinement, MacAlpine & Stone 2018). It is
// built as a layer that uses both, with the upper layer's task, `hold:` (tasks/reopened_task.hpp)
// the upper result and `reopen` the named lower parameters: its space is those parameters only.
// The result it hands the layers that use it is the refined lower result (parts/<layer>.yaml).
// `seam: {layer: LOWER, in: UPPER, as: SETTING, parameters: [...], own: [...]}` joins two layers
// learned apart (MacAlpine & Stone's combining of independently learned behaviours): LOWER is
// handed to UPPER's task through SETTING, and only the named parameters where they meet are
// learned, LOWER's and (`own`, the layer's space) UPPER's, every other one held.
struct LayerRefine {
  std::string layer;  // the lower layer whose parameters are re-optimised
  std::string in;     // the upper layer whose task and held policy are the context
  bool seam = false;
};

// The task setting through which a refine layer is handed the upper layer's result to hold.
inline constexpr const char* kHoldSetting = "hold";

// `concurrent: {layer: gait, parameters: [...], every: N, weight: W, from: learned|initial}`:
// the layer re-opens the named (by default all) parameters of a bottom layer it uses, as `reopen:`
// does, and scores each candidate also in that layer's own task: one trial of it per N trials of
// its own, its score the layer's own plus W times the lower task's (concurrent layered learning,
// Whiteson & Stone 2003; tasks/reopened_task.hpp). `from: initial` starts the re-opened
// parameters from the lower layer's initial policy instead of its learned one.
struct LayerConcurrent {
  int every = 1;
  double weight = 0;
  bool from_initial = false;
  ConfigNode task;       // the lower layer's task node
  ParameterSpace space;  // and its space
};

struct Layer {
  std::string name;
  LearnConfig config;  // seed and robots are the stack's; config.task holds no input settings
  std::vector<LayerUse> uses;
  std::vector<LayerReopen> reopen;
  std::optional<LayerRefine> refine;
  std::optional<LayerConcurrent> concurrent;  // then reopen holds its one entry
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
