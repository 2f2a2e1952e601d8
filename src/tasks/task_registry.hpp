// Tasks by name: the `task:` node of a config names one and holds its settings.
#pragma once

#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "core/config_node.hpp"
#include "core/parameter_space.hpp"
#include "core/task.hpp"

namespace laylearn {

// `config_dir` is the folder of the config file: relative paths in the task node start there.
// Unknown names, unknown keys and bad settings are InputErrors.
std::unique_ptr<Task> make_task(const ConfigNode& task_node, const ParameterSpace& space,
                                const std::filesystem::path& config_dir);
std::vector<std::string> task_names();

}  // namespace laylearn
