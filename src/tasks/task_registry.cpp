#include "tasks/task_registry.hpp"

#include <utility>

#include "core/format.hpp"
#include "tasks/ball_acquisition.hpp"
#include "tasks/benchmark_tasks.hpp"

namespace laylearn {
namespace {

using Factory = std::unique_ptr<Task> (*)(const ConfigNode&, const ParameterSpace&,
                                          const std::filesystem::path&);

// A new task is one line here.
const std::vector<std::pair<std::string, Factory>>& table() {
  static const std::vector<std::pair<std::string, Factory>> t = {
      {"noisy_quadratic", &make_noisy_quadratic},
      {"bernoulli", &make_bernoulli},
      {"ball_acquisition", &make_ball_acquisition},
  };
  return t;
}

}  // namespace

std::vector<std::string> task_names() {
  std::vector<std::string> out;
  for (const auto& [name, factory] : table()) out.push_back(name);
  return out;
}

std::unique_ptr<Task> make_task(const ConfigNode& task_node, const ParameterSpace& space,
                                const std::filesystem::path& config_dir) {
  task_node.expect_map();
  const ConfigNode name = task_node.at("name");
  const std::string n = name.as_string();
  for (const auto& [key, factory] : table()) {
    if (key == n) return factory(task_node, space, config_dir);
  }
  name.fail("one of the tasks {" + join(task_names(), ", ") + "}");
}

}  // namespace laylearn
