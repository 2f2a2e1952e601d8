// Tasks by name from Python (tasks/task_registry.hpp), and Python tasks: a Python callable
// registered as a task, learned through the same C++ bookkeeping as a C++ task.
#include <pybind11/eigen.h>
#include <pybind11/functional.h>
#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>

#include <cmath>
#include <map>
#include <mutex>
#include <stdexcept>

#include "bindings.hpp"
#include "convert.hpp"
#include "core/errors.hpp"
#include "core/task.hpp"
#include "eval/evaluator.hpp"
#include "python_task.hpp"
#include "tasks/task_registry.hpp"

namespace laylearn::python {
namespace {

// What register_task was given. The callable is dropped with the GIL held (the table is
// emptied at interpreter exit, from Python's atexit).
struct PythonTaskEntry {
  py::object function;
  std::string score_unit;
  std::optional<ValueRange> range;
  std::optional<nlohmann::json> settings;  // the defaults; none: the task node holds only `name`
  ~PythonTaskEntry() {
    if (Py_IsInitialized()) {
      py::gil_scoped_acquire gil;
      function = py::object();
    } else {
      function.release();  // the interpreter is gone: nothing left to release it to
    }
  }
};

struct PythonTaskTable {
  std::mutex mutex;
  std::map<std::string, std::shared_ptr<PythonTaskEntry>> entries;
};

PythonTaskTable& python_tasks() {
  static auto* t = new PythonTaskTable;  // never destroyed: emptied at exit instead
  return *t;
}

std::shared_ptr<PythonTaskEntry> find_python_task(const std::string& name) {
  PythonTaskTable& t = python_tasks();
  std::lock_guard lock(t.mutex);
  const auto it = t.entries.find(name);
  return it == t.entries.end() ? nullptr : it->second;
}

double finite(const py::handle& v, const std::string& what) {
  double d = 0;
  try {
    d = py::float_(py::reinterpret_borrow<py::object>(v)).cast<double>();
  } catch (const py::error_already_set&) {
    throw std::runtime_error(what + " is not a number: " + py::repr(v).cast<std::string>());
  }
  if (!std::isfinite(d)) throw std::runtime_error(what + " is not finite");
  return d;
}

// One trial outcome as a Python callable may give it: a laylearn.TrialOutcome, a tuple
// (value, robot_seconds[, detail]) or a dict {value, robot_seconds[, detail]}.
TrialOutcome outcome_arg(const py::handle& v, const std::string& what) {
  if (py::isinstance<TrialOutcome>(v)) return v.cast<TrialOutcome>();
  TrialOutcome t;
  py::object detail = py::none();
  if (py::isinstance<py::dict>(v)) {
    const auto d = v.cast<py::dict>();
    for (const auto& [k, item] : d) {
      const std::string key = py::str(k).cast<std::string>();
      if (key != "value" && key != "robot_seconds" && key != "detail")
        throw std::runtime_error(what + " has the key '" + key +
                                 "' (a trial outcome's keys are value, robot_seconds, detail)");
    }
    if (!d.contains("value") || !d.contains("robot_seconds"))
      throw std::runtime_error(what + " lacks 'value' or 'robot_seconds'");
    t.value = finite(d["value"], what + "'s value");
    t.robot_seconds = finite(d["robot_seconds"], what + "'s robot_seconds");
    if (d.contains("detail")) detail = d["detail"];
  } else if (py::isinstance<py::tuple>(v) || py::isinstance<py::list>(v)) {
    const auto s = v.cast<py::sequence>();
    if (s.size() != 2 && s.size() != 3)
      throw std::runtime_error(what + " is a sequence of " + std::to_string(s.size()) +
                               " items, not (value, robot_seconds[, detail])");
    t.value = finite(s[0], what + "'s value");
    t.robot_seconds = finite(s[1], what + "'s robot_seconds");
    if (s.size() == 3) detail = s[2];
  } else {
    throw std::runtime_error(what + " is " + py::repr(v).cast<std::string>() +
                             ", not a TrialOutcome, a tuple (value, robot_seconds[, detail]) or a "
                             "dict {value, robot_seconds[, detail]}");
  }
  if (t.robot_seconds < 0) throw std::runtime_error(what + "'s robot_seconds is negative");
  if (!detail.is_none()) {
    if (!py::isinstance<py::dict>(detail))
      throw std::runtime_error(what + "'s detail is not a dict");
    t.detail = to_json(detail, what + "'s detail");
  }
  return t;
}

class PythonWorker final : public Worker {
 public:
  PythonWorker(std::string name, std::shared_ptr<PythonTaskEntry> entry, const ParameterSpace& space,
               std::optional<nlohmann::json> settings)
      : name_(std::move(name)), entry_(std::move(entry)), space_(space), settings_(std::move(settings)) {}

  std::vector<TrialOutcome> evaluate(const Policy& policy, int trials, const Seed& seed,
                                     const TrialCallback& on_trial) override {
    std::vector<TrialOutcome> out;
    {
      // The GIL is held only while Python runs: robots on other threads take turns here.
      py::gil_scoped_acquire gil;
      try {
        py::dict p;
        for (std::size_t i = 0; i < space_.size(); ++i)
          p[py::str(space_[i].name)] = policy[static_cast<Eigen::Index>(i)];
        const py::object r = settings_ ? entry_->function(p, trials, seed.value(), from_json(*settings_))
                                       : entry_->function(p, trials, seed.value());
        const std::string what = "Python task '" + name_ + "'";
        if (!py::isinstance<py::list>(r) && !py::isinstance<py::tuple>(r))
          throw std::runtime_error(what + " returned " + py::repr(r).cast<std::string>() +
                                   ", not a list of trial outcomes");
        const auto items = r.cast<py::sequence>();
        if (static_cast<int>(items.size()) != trials)
          throw std::runtime_error(what + " returned " + std::to_string(items.size()) +
                                   " trial outcomes for " + std::to_string(trials) + " trials");
        for (std::size_t k = 0; k < items.size(); ++k)
          out.push_back(outcome_arg(items[k], what + "'s trial " + std::to_string(k)));
      } catch (py::error_already_set& e) {
        throw std::runtime_error("Python task '" + name_ + "' raised " + e.what());
      }
    }
    if (on_trial) {
      for (int k = 0; k < trials; ++k) on_trial(k, out[static_cast<std::size_t>(k)]);
    }
    return out;
  }

 private:
  std::string name_;
  std::shared_ptr<PythonTaskEntry> entry_;
  const ParameterSpace& space_;
  std::optional<nlohmann::json> settings_;
};

class PythonTask final : public Task {
 public:
  PythonTask(std::string name, std::shared_ptr<PythonTaskEntry> entry, ParameterSpace space,
             std::optional<nlohmann::json> settings)
      : name_(std::move(name)), entry_(std::move(entry)), space_(std::move(space)),
        settings_(std::move(settings)) {}
  std::string name() const override { return name_; }
  const ParameterSpace& space() const override { return space_; }
  std::string score_unit() const override { return entry_->score_unit; }
  std::unique_ptr<Worker> make_worker() const override {
    return std::make_unique<PythonWorker>(name_, entry_, space_, settings_);
  }
  std::optional<ValueRange> trial_value_range() const override { return entry_->range; }

 private:
  std::string name_;
  std::shared_ptr<PythonTaskEntry> entry_;
  ParameterSpace space_;
  std::optional<nlohmann::json> settings_;
};

std::unique_ptr<Task> make_python_task(const std::string& name, const ConfigNode& node,
                                       const ParameterSpace& space) {
  const std::shared_ptr<PythonTaskEntry> e = find_python_task(name);
  if (!e) throw std::runtime_error("the Python task '" + name + "' is no longer registered");
  std::vector<std::string> keys{"name"};
  if (e->settings) {
    for (const auto& [k, v] : e->settings->items()) keys.push_back(k);
  }
  node.check_keys(keys);
  if (!e->settings) return std::make_unique<PythonTask>(name, e, space, std::nullopt);
  nlohmann::json settings = *e->settings;
  py::gil_scoped_acquire gil;
  for (const auto& [k, fallback] : e->settings->items()) {
    const auto n = node.get(k);
    if (!n) continue;
    // The setting as YAML reads it, checked against the default's JSON type.
    nlohmann::json v = to_json(from_yaml(n->yaml()), node.file() + " " + n->path());
    const bool both_numbers = v.is_number() && fallback.is_number();
    if (!fallback.is_null() && v.type() != fallback.type() && !both_numbers) {
      n->fail("a " + std::string(fallback.type_name()) + " (the type of the default, " +
              fallback.dump() + ")");
    }
    if (both_numbers && fallback.is_number_float()) v = v.get<double>();
    settings[k] = std::move(v);
  }
  return std::make_unique<PythonTask>(name, e, space, std::move(settings));
}

// A task made from Python for evaluating policies directly (one robot, made on first use).
class PyTask {
 public:
  explicit PyTask(std::unique_ptr<Task> task) : task_(std::move(task)) {}
  std::vector<TrialOutcome> evaluate(const py::handle& policy, int trials, const py::handle& seed) {
    if (trials < 1) throw py::value_error("trials: a whole number >= 1, not " + std::to_string(trials));
    const Policy p = policy_arg(task_->space(), policy);
    if (!task_->space().contains(p)) throw py::value_error("the policy lies outside the space's bounds");
    const Seed s = seed_arg(seed);
    py::gil_scoped_release release;
    std::lock_guard lock(mutex_);
    if (!worker_) worker_ = task_->make_worker();
    return worker_->evaluate(p, trials, s, nullptr);
  }
  // A batch on `robots` robots, each on a C++ thread of its own (eval/evaluator.hpp's
  // ThreadEvaluator): results in the order given, the same whatever the number of robots.
  std::vector<std::vector<TrialOutcome>> evaluate_many(const py::sequence& policies, int trials,
                                                       const py::sequence& seeds, int robots) {
    if (trials < 1) throw py::value_error("trials: a whole number >= 1, not " + std::to_string(trials));
    if (robots < 1 || robots > 1024) throw py::value_error("robots: a whole number from 1 to 1024");
    if (policies.size() != seeds.size())
      throw py::value_error("evaluate_many takes one seed per policy: " +
                            std::to_string(policies.size()) + " policies, " +
                            std::to_string(seeds.size()) + " seeds");
    std::vector<EvalJob> jobs;
    for (std::size_t i = 0; i < policies.size(); ++i) {
      EvalJob j{policy_arg(task_->space(), policies[i]), trials, seed_arg(seeds[i])};
      if (!task_->space().contains(j.policy))
        throw py::value_error("policy " + std::to_string(i) + " lies outside the space's bounds");
      jobs.push_back(std::move(j));
    }
    std::vector<EvalResult> results;
    {
      py::gil_scoped_release release;
      std::lock_guard lock(mutex_);
      if (!evaluator_ || evaluator_->robots() != robots) {
        evaluator_.reset();
        evaluator_ = std::make_unique<ThreadEvaluator>(*task_, robots);
      }
      results = evaluator_->evaluate(jobs, nullptr);
    }
    std::vector<std::vector<TrialOutcome>> out;
    for (EvalResult& r : results) out.push_back(std::move(r.trials));
    return out;
  }
  double score(const std::vector<TrialOutcome>& trials) const { return task_->aggregate(trials); }
  const Task& task() const { return *task_; }
  ~PyTask() {
    // The robots' threads may call into Python (a Python task): stop them without the GIL.
    py::gil_scoped_release release;
    evaluator_.reset();
    worker_.reset();
  }

 private:
  std::unique_ptr<Task> task_;
  std::mutex mutex_;
  std::unique_ptr<Worker> worker_;
  std::unique_ptr<ThreadEvaluator> evaluator_;
};

}  // namespace

bool is_python_task(const std::string& name) { return find_python_task(name) != nullptr; }

void bind_tasks(py::module_& m) {
  py::class_<TrialOutcome>(m, "TrialOutcome", "One trial's outcome (core/task.hpp)")
      .def(py::init([](double value, double robot_seconds, const py::object& detail) {
             TrialOutcome t;
             t.value = value;
             t.robot_seconds = robot_seconds;
             if (!detail.is_none()) t.detail = to_json(detail, "TrialOutcome detail");
             if (!t.detail.is_object()) throw py::value_error("a trial's detail is a dict");
             return t;
           }),
           py::arg("value"), py::arg("robot_seconds"), py::arg("detail") = py::none())
      .def_readwrite("value", &TrialOutcome::value)
      .def_readwrite("robot_seconds", &TrialOutcome::robot_seconds)
      .def_property(
          "detail", [](const TrialOutcome& t) { return from_json(t.detail); },
          [](TrialOutcome& t, const py::dict& d) { t.detail = to_json(d, "TrialOutcome detail"); })
      .def("to_dict", [](const TrialOutcome& t) { return from_json(t.to_json()); })
      .def("__eq__", [](const TrialOutcome& a, const TrialOutcome& b) { return a == b; })
      .def("__repr__", [](const TrialOutcome& t) {
        return "laylearn.TrialOutcome(value=" + py::repr(py::float_(t.value)).cast<std::string>() +
               ", robot_seconds=" + py::repr(py::float_(t.robot_seconds)).cast<std::string>() +
               ", detail=" + t.detail.dump() + ")";
      });

  py::class_<PyTask>(m, "Task", "A task made by laylearn.make_task; one robot, made on first use")
      .def("evaluate", &PyTask::evaluate, py::arg("policy"), py::arg("trials"), py::arg("seed"),
           "Runs `trials` trials of `policy` on this task's robot: trial k draws from "
           "Seed(seed).child(k), as in a learning run. The GIL is released while it runs.")
      .def("evaluate_many", &PyTask::evaluate_many, py::arg("policies"), py::arg("trials"),
           py::arg("seeds"), py::arg("robots") = 2,
           "Evaluates a batch: policy i's `trials` trials from seeds[i], on `robots` robots "
           "stepping on C++ threads at once (the GIL released; Python tasks take it per call). "
           "A list of trial lists, in the order given, the same whatever the number of robots.")
      .def("score", &PyTask::score, py::arg("trials"),
           "The task's score of a policy's trials (the mean value by default)")
      .def(
          "summarise",
          [](const PyTask& t, const std::vector<TrialOutcome>& trials) {
            return from_json(t.task().summarise(trials));
          },
          py::arg("trials"),
          "What the trials came to, as `laylearn evaluate --json` gives it (Task::summarise): "
          "trials, score, score_unit, mean_value, ci95 {lo, hi, method} or None, robot_seconds, "
          "and what the task adds under its own name")
      .def_property_readonly("name", [](const PyTask& t) { return t.task().name(); })
      .def_property_readonly("score_unit", [](const PyTask& t) { return t.task().score_unit(); })
      .def_property_readonly("space", [](const PyTask& t) { return t.task().space(); })
      .def_property_readonly("trial_value_range", [](const PyTask& t) -> py::object {
        const auto r = t.task().trial_value_range();
        if (!r) return py::none();
        return py::make_tuple(r->lo, r->hi);
      });

  m.def(
      "make_task",
      [](const py::dict& task, const ParameterSpace& space, const std::filesystem::path& config_dir) {
        const ConfigNode node = config_node(task, "make_task", "task");
        return std::make_unique<PyTask>(make_task(node, space, config_dir));
      },
      py::arg("task"), py::arg("space"), py::arg("config_dir") = std::filesystem::path("."),
      "The task a config's task: node describes ({'name': ..., settings...}) over `space`; "
      "relative paths in it start at config_dir");
  m.def("task_names", &task_names, "The tasks a config's task: node can name");

  m.def(
      "register_task",
      [](const std::string& name, const py::function& function, const std::string& score_unit,
         const py::object& value_range, const py::object& settings, const py::object& inputs) {
        std::vector<TaskInput> accepted;
        if (!inputs.is_none()) {
          for (const auto& [setting, what] : inputs.cast<std::vector<std::pair<std::string, std::string>>>()) {
            if (settings.is_none() || !settings.cast<py::dict>().contains(py::str(setting)))
              throw py::value_error("inputs: the setting '" + setting +
                                    "' a lower layer's result goes into must be one of settings");
            accepted.push_back({setting, what});
          }
        }
        auto e = std::make_shared<PythonTaskEntry>();
        e->function = function;
        e->score_unit = score_unit;
        if (!value_range.is_none()) {
          const auto r = value_range.cast<std::pair<double, double>>();
          if (!(r.first <= r.second))
            throw py::value_error("value_range: (lo, hi) with lo <= hi");
          e->range = ValueRange{r.first, r.second};
        }
        if (!settings.is_none()) {
          if (!py::isinstance<py::dict>(settings))
            throw py::type_error("settings: a dict {key: default}");
          e->settings = to_json(settings, "register_task settings");
          if (e->settings->contains("name"))
            throw py::value_error("settings: 'name' is the task node's name, not a setting");
        }
        {
          PythonTaskTable& t = python_tasks();
          std::lock_guard lock(t.mutex);
          if (t.entries.count(name) != 0)
            throw py::value_error("register_task: task '" + name + "' exists");
          t.entries[name] = e;
        }
        try {
          register_task(name, [name](const ConfigNode& node, const ParameterSpace& space,
                                     const std::filesystem::path&) {
            return make_python_task(name, node, space);
          }, accepted);
        } catch (...) {
          PythonTaskTable& t = python_tasks();
          std::lock_guard lock(t.mutex);
          t.entries.erase(name);
          throw;
        }
      },
      py::arg("name"), py::arg("function"), py::kw_only(), py::arg("score_unit") = "score",
      py::arg("value_range") = py::none(), py::arg("settings") = py::none(),
      py::arg("inputs") = py::none(),
      "Registers a Python task under `name` beside the C++ tasks: learn and experiment files "
      "name it in task:. function(policy: dict, trials: int, seed: int[, settings: dict]) returns "
      "`trials` outcomes (TrialOutcome, (value, robot_seconds[, detail]) or a dict). With "
      "settings={key: default}, the task node may set those keys and the function gets them "
      "as a fourth argument. inputs=[(setting, what)] lists the settings through which a layer of "
      "a stack receives a lower layer's result (uses:, docs/layered-learning.md): the stack "
      "writes the lower result.yaml's path into that setting. A name is registered once per "
      "process.");
  m.def("python_task_names", [] {
    std::vector<std::string> out;
    PythonTaskTable& t = python_tasks();
    std::lock_guard lock(t.mutex);
    for (const auto& [k, v] : t.entries) out.push_back(k);
    return out;
  });
  // The callables are released while the interpreter still runs.
  py::module_::import("atexit").attr("register")(py::cpp_function([] {
    std::map<std::string, std::shared_ptr<PythonTaskEntry>> gone;
    {
      PythonTaskTable& t = python_tasks();
      std::lock_guard lock(t.mutex);
      gone.swap(t.entries);
    }
  }));
}

}  // namespace laylearn::python
