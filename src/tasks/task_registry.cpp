#include "tasks/task_registry.hpp"

#include <deque>
#include <mutex>
#include <stdexcept>
#include <utility>

#include "core/format.hpp"
#include "tasks/ball_acquisition.hpp"
#include "tasks/benchmark_tasks.hpp"
#include "tasks/gait_traversal.hpp"
#include "tasks/reopened_task.hpp"
#include "tasks/shifted_quadratic.hpp"

namespace laylearn {
namespace {

struct Entry {
  std::string name;
  TaskFactory factory;
  std::vector<TaskInput> inputs;  // what it accepts from lower layers (docs/layered-learning.md)
};

// The shipped tasks, then any registered by the program (register_task). A deque: entries are
// only appended, so pointers to them stay valid while others are added.
struct Table {
  std::mutex mutex;
  std::deque<Entry> entries;
};

// A new shipped task is one entry here.
Table& table() {
  static Table t{{},
                 {
                     {"noisy_quadratic", &make_noisy_quadratic, {}},
                     {"bernoulli", &make_bernoulli, {}},
                     {"shifted_quadratic",
                      &make_shifted_quadratic,
                      {{"lower", "its policy's values shift this task's optimum (docs/benchmark-tasks.md)"}}},
                     {"gait_traversal", &make_gait_traversal, {}},
                     {"ball_acquisition", &make_ball_acquisition, {{"gait", "the gait every trial walks on (a gait file, or the gait inline)"}}},
                 }};
  return t;
}

const Entry* find(const std::string& name) {
  Table& t = table();
  std::lock_guard lock(t.mutex);
  for (const Entry& e : t.entries) {
    if (e.name == name) return &e;
  }
  return nullptr;
}

}  // namespace

std::vector<std::string> task_names() {
  Table& t = table();
  std::lock_guard lock(t.mutex);
  std::vector<std::string> out;
  for (const Entry& e : t.entries) out.push_back(e.name);
  return out;
}

void register_task(const std::string& name, TaskFactory factory, std::vector<TaskInput> inputs) {
  if (name.empty()) throw std::invalid_argument("register_task: an empty task name");
  if (!factory) throw std::invalid_argument("register_task: task '" + name + "' has no factory");
  Table& t = table();
  std::lock_guard lock(t.mutex);
  for (const Entry& e : t.entries) {
    if (e.name == name) throw std::invalid_argument("register_task: task '" + name + "' exists");
  }
  t.entries.push_back({name, std::move(factory), std::move(inputs)});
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
  // Any task with inputs may re-open parameters of the lower results it is handed.
  if (task_node.has("reopen")) {
    std::vector<std::string> settings;
    for (const TaskInput& in : e->inputs) settings.push_back(in.setting);
    return make_reopened_task(task_node, space, config_dir, settings, e->factory);
  }
  return e->factory(task_node, space, config_dir);
}

}  // namespace laylearn
