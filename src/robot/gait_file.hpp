// Gait files: policy files (docs/policy-file.md) over the 12 gait parameters, checked against
// the canonical gait space configs/gait-space.yaml.
#pragma once

#include <string>

#include "core/config_node.hpp"
#include "core/parameter_space.hpp"
#include "robot/gait_params.hpp"

namespace laylearn {

std::string configs_dir();      // <data dir>/configs (core/data_dir.hpp)
std::string gait_space_path();  // configs/gait-space.yaml
std::string initial_gait_path();  // configs/gait-initial.yaml

// The canonical gait space (read once; InputError if the file is bad).
const ParameterSpace& gait_space();
// Reads a gait file; a missing or unknown parameter or a value outside the gait space's bounds
// is an InputError naming the file and key.
GaitParams read_gait_file(const std::string& path);
// The same check for a gait given inline, a map {parameter: value} (a policy file's `policy`).
GaitParams gait_from_config(const ConfigNode& policy);

}  // namespace laylearn
