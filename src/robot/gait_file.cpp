#include "robot/gait_file.hpp"

#include <cstdlib>
#include <filesystem>

#include "core/config_node.hpp"
#include "core/data_dir.hpp"
#include "core/policy_file.hpp"

namespace laylearn {

std::string configs_dir() { return (data_dir() / "configs").string(); }

std::string gait_space_path() { return (std::filesystem::path(configs_dir()) / "gait-space.yaml").string(); }
std::string initial_gait_path() { return (std::filesystem::path(configs_dir()) / "gait-initial.yaml").string(); }

const ParameterSpace& gait_space() {
  static const ParameterSpace space = [] {
    ParameterSpace s = ParameterSpace::from_config(ConfigNode::load_file(gait_space_path()));
    // The space must hold exactly the walk engine's parameters.
    GaitParams::from_policy(s, s.initial());
    return s;
  }();
  return space;
}

GaitParams read_gait_file(const std::string& path) {
  const ParameterSpace& space = gait_space();
  return GaitParams::from_policy(space, read_policy_file(path, space));
}

GaitParams gait_from_config(const ConfigNode& policy) {
  const ParameterSpace& space = gait_space();
  return GaitParams::from_policy(space, space.policy_from_config(policy));
}

}  // namespace laylearn
