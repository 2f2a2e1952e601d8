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

// A lower layer's frozen result that a task accepts (layered learning's interaction, facts
// section 1): the stack writes the path of the lower layer's result.yaml into the task setting
// `setting` (e.g. ball acquisition's `gait:`), so a task needs no other way to receive it.
struct TaskInput {
  std::string setting;  // the task key that takes the result file's path
  std::string what;     // what the task does with it (for messages and docs)
};

// `config_dir` is the folder of the config file: relative paths in the task node start there.
// Unknown names, unknown keys and bad settings are InputErrors. A node with a `reopen:` key makes
// the task with some parameters of its lower-layer results in its policy (tasks/reopened_task.hpp).
std::unique_ptr<Task> make_task(const ConfigNode& task_node, const ParameterSpace& space,
                                const std::filesystem::path& config_dir);
std::vector<std::string> task_names();
bool is_task(const std::string& name);
// The lower-layer results task `name` accepts (empty for tasks that stand alone). Throws
// std::invalid_argument for an unknown task.
const std::vector<TaskInput>& task_inputs(const std::string& name);

// Adds a task under `name` beside the shipped ones, for programs built on the library
// (examples/custom-layer/, docs/library.md): experiment and learn files name it in `task:` like
// any other. `inputs` are the lower-layer results it accepts, as above. Register before running
// anything that reads configs; registration is thread-safe. Throws std::invalid_argument for an
// empty name, an empty factory or a name already taken.
void register_task(const std::string& name, TaskFactory factory,
                   std::vector<TaskInput> inputs = {});

}  // namespace laylearn
