// The learn config (docs/configs.md): one layer's task, space, learner, trials and budget.
#pragma once

#include <yaml-cpp/yaml.h>

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "core/config_node.hpp"
#include "core/parameter_space.hpp"
#include "eval/backend.hpp"

namespace laylearn {

struct LearnBudget {
  std::optional<std::int64_t> iterations;  // stop after this many iterations
  std::optional<std::int64_t> trials;      // never start an iteration that would pass this
};

struct LearnConfig {
  std::filesystem::path file;  // the config file as given
  std::string layer;           // default: the task's name
  std::uint64_t seed = 1;
  int robots = 1;
  BackendConfig backend;  // how trials reach robots; never changes a result
  ConfigNode task;  // name and the task's settings
  ParameterSpace space;
  ConfigNode learner;  // name and the learner's settings
  int trials_per_policy = 1;
  LearnBudget budget;
  int final_trials = 1;  // default: trials_per_policy
  // Task settings a stack filled with the paths of lower layers' frozen results (whose content
  // it checks by digest): a resume accepts another path there (the stack was moved or copied).
  std::vector<std::string> input_settings;

  std::filesystem::path dir() const { return file.parent_path(); }
};

// Reads and checks a learn config; every problem is an InputError naming file, key and line.
LearnConfig read_learn_config(const std::filesystem::path& file);

// Reads what a learn config and a layer of a stack share (task, space or space_file, learner,
// trials_per_policy, budget, final_trials) from `node` into `config`; `config.file` must be set
// (relative paths start at its folder). Keys are not checked here: the caller knows which belong.
void read_layer_settings(const ConfigNode& node, LearnConfig& config);
// The part of them that is about learning alone (learner, trials_per_policy, budget,
// final_trials): what a stack's refine layer gives, its task and space coming from other layers.
void read_learning_settings(const ConfigNode& node, LearnConfig& config);
// `seed:` (a whole number >= 0) and `robots:` (1 to 1024), as in a learn config.
std::uint64_t read_seed(const ConfigNode& node);
int read_robots(const ConfigNode& node);

// A space as config.yaml lists it: one flow map {name, unit, initial, increment, lower, upper}
// per dimension, numbers in their shortest exact form.
YAML::Node space_yaml(const ParameterSpace& space);

// The config with every default filled in and the space inline: what config.yaml of a run holds.
// `learner_settings` (Learner::settings()) supplies the learner's defaults.
YAML::Node resolved_config(const LearnConfig& config, const nlohmann::json& learner_settings);
std::string to_yaml_text(const YAML::Node& node);

// The key path of the first difference between two configs ("" when they are the same), not
// counting `robots` and `backend`, which do not change any result, nor the task settings named
// in `ignored_task_settings`.
std::string first_config_difference(const YAML::Node& a, const YAML::Node& b,
                                    const std::vector<std::string>& ignored_task_settings = {});

}  // namespace laylearn
