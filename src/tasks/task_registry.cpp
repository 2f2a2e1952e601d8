#include "tasks/task_registry.hpp"

#include <stdexcept>
#include <utility>

#include "core/format.hpp"
#include "tasks/ball_acquisition.hpp"
#include "tasks/benchmark_tasks.hpp"
#include "tasks/gait_traversal.hpp"
#include "tasks/shifted_quadratic.hpp"

namespace laylearn {
namespace {

using Factory = std::unique_ptr<Task> (*)(const ConfigNode&, const ParameterSpace&,
                                          const std::filesystem::path&);

struct Entry {
  std::string name;
  Factory factory;
  std::vector<TaskInput> inputs;  // what it accepts from lower layers (docs/layered-learning.md)
};

// A new task is one entry here.
const std::vector<Entry>& table() {
  static const std::vector<Entry> t = {
      {"noisy_quadratic", &make_noisy_quadratic, {}},
      {"bernoulli", &make_bernoulli, {}},
      {"shifted_quadratic",
       &make_shifted_quadratic,
       {{"lower", "its policy's values shift this task's optimum (docs/benchmark-tasks.md)"}}},
      {"gait_traversal", &make_gait_traversal, {}},
      {"ball_acquisition", &make_ball_acquisition, {{"gait", "the gait every trial walks on (a gait file, or the gait inline)"}}},
  };
  return t;
}

const Entry* find(const std::string& name) {
  for (const Entry& e : table()) {
    if (e.name == name) return &e;
  }
  return nullptr;
}

}  // namespace

std::vector<std::string> task_names() {
  std::vector<std::string> out;
  for (const Entry& e : table()) out.push_back(e.name);
  return out;
}

bool is_task(const std::string& name) { return find(name) != nullptr; }

const std::vector<TaskInput>& task_inputs(const std::string& name) {
  const Entry* e = find(name);
  if (e == nullptr) throw std::invalid_argument("task_inputs: no task '" + name + "'");
  return e->inputs;
}

std::unique_ptr<Task> make_task(const ConfigNode& task_node, const ParameterSpace& space,
                                const std::filesystem::path& config_dir) {
  task_node.expect_map();
  const ConfigNode name = task_node.at("name");
  const Entry* e = find(name.as_string());
  if (e == nullptr) name.fail("one of the tasks {" + join(task_names(), ", ") + "}");
  return e->factory(task_node, space, config_dir);
}

}  // namespace laylearn
