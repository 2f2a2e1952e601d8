// Learners by name, with ask/tell over numpy arrays (learn/registry.hpp, learn/learner.hpp).
#include <pybind11/eigen.h>
#include <pybind11/stl.h>

#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <stdexcept>
#include <vector>

#include "bindings.hpp"
#include "convert.hpp"
#include "learn/registry.hpp"

namespace laylearn::python {
namespace {

// A learner and the batch it last handed out (tell pairs the scores with it).
class PyLearner {
 public:
  PyLearner(std::unique_ptr<Learner> learner, ParameterSpace space)
      : learner_(std::move(learner)), space_(std::move(space)) {}

  std::vector<Policy> ask() {
    std::vector<Candidate> batch;
    {
      py::gil_scoped_release release;
      batch = learner_->ask();
    }
    std::vector<Policy> out;
    for (const Candidate& c : batch) out.push_back(c.values);
    pending_ = std::move(batch);
    return out;
  }

  void tell(const std::vector<double>& scores) {
    if (!pending_) throw std::logic_error("tell() before ask(): no batch is waiting for scores");
    if (scores.size() != pending_->size()) {
      throw py::value_error("tell() takes one score per policy of the last ask(): " +
                            std::to_string(pending_->size()) + " expected, " +
                            std::to_string(scores.size()) + " given");
    }
    std::vector<Evaluated> told;
    for (std::size_t i = 0; i < scores.size(); ++i) {
      if (!std::isfinite(scores[i]))
        throw py::value_error("score " + std::to_string(i) + " is not finite");
      told.push_back({(*pending_)[i], scores[i]});
    }
    {
      py::gil_scoped_release release;
      learner_->tell(told);
    }
    pending_.reset();
  }

  py::list annotations() const {
    py::list out;
    if (pending_) {
      for (const Candidate& c : *pending_) out.append(from_json(c.annotations));
    }
    return out;
  }

  Policy recommend() const { return learner_->recommend(); }
  std::string name() const { return learner_->name(); }
  py::object settings() const { return from_json(learner_->settings()); }
  py::object state() const { return from_json(learner_->state()); }
  void restore(const py::handle& state) {
    const nlohmann::json j = to_json(state, "restore");
    {
      py::gil_scoped_release release;
      learner_->restore(j);
    }
    pending_.reset();
  }
  bool waiting() const { return pending_.has_value(); }
  const ParameterSpace& space() const { return space_; }

 private:
  std::unique_ptr<Learner> learner_;
  ParameterSpace space_;
  std::optional<std::vector<Candidate>> pending_;
};

// Python's exceptions from a learner's method as the run's RuntimeError, naming the learner.
template <class F>
auto guarded(const std::string& name, const char* what, F f) {
  try {
    return f();
  } catch (py::error_already_set& e) {
    throw std::runtime_error("the Python learner '" + name + "': " + what + "() raised " + e.what());
  } catch (const py::builtin_exception& e) {
    throw std::runtime_error("the Python learner '" + name + "': " + what + "(): " + e.what());
  } catch (const std::runtime_error& e) {
    throw std::runtime_error("the Python learner '" + name + "': " + what + "(): " + e.what());
  }
}

// A Python object behind the Learner interface (laylearn.register_learner): ask() -> list of
// policies (each a sequence, or a (policy, annotations dict) pair), tell(scores), recommend(),
// settings() -> dict, state() -> JSON-compatible, restore(state). The GIL is taken for each call.
class PythonLearner final : public Learner {
 public:
  PythonLearner(std::string name, py::object object, ParameterSpace space)
      : name_(std::move(name)), object_(std::move(object)), space_(std::move(space)) {}
  ~PythonLearner() override {
    if (Py_IsInitialized()) {
      py::gil_scoped_acquire gil;
      object_ = py::object();
    } else {
      object_.release();
    }
  }
  std::string name() const override { return name_; }
  std::vector<Candidate> ask() override {
    py::gil_scoped_acquire gil;
    return guarded(name_, "ask", [&] {
      const py::object r = object_.attr("ask")();
      std::vector<Candidate> out;
      std::size_t i = 0;
      for (const auto& item : r) {
        Candidate c;
        py::handle policy = item;
        if (py::isinstance<py::tuple>(item) && py::len(item) == 2) {
          const auto pair = item.cast<py::tuple>();
          policy = pair[0];
          c.annotations = to_json(pair[1], "Python learner '" + name_ + "' annotations");
          if (!c.annotations.is_object())
            throw std::runtime_error("its annotations of policy " + std::to_string(i) +
                                     " are not a dict");
        }
        c.values = policy_arg(space_, policy);
        if (!space_.contains(c.values))
          throw std::runtime_error("policy " + std::to_string(i) + " lies outside the space's bounds");
        out.push_back(std::move(c));
        ++i;
      }
      if (out.empty()) throw std::runtime_error("an empty batch");
      return out;
    });
  }
  void tell(std::span<const Evaluated> batch) override {
    py::gil_scoped_acquire gil;
    guarded(name_, "tell", [&] {
      py::list scores;
      for (const Evaluated& e : batch) scores.append(e.score);
      object_.attr("tell")(scores);
      return 0;
    });
  }
  Policy recommend() const override {
    py::gil_scoped_acquire gil;
    return guarded(name_, "recommend", [&] {
      const Policy p = policy_arg(space_, object_.attr("recommend")());
      if (!space_.contains(p)) throw std::runtime_error("it lies outside the space's bounds");
      return p;
    });
  }
  nlohmann::json settings() const override {
    py::gil_scoped_acquire gil;
    return guarded(name_, "settings", [&] {
      nlohmann::json j = to_json(object_.attr("settings")(), "Python learner settings");
      if (!j.is_object()) throw std::runtime_error("not a dict");
      return j;
    });
  }
  nlohmann::json state() const override {
    py::gil_scoped_acquire gil;
    return guarded(name_, "state", [&] { return to_json(object_.attr("state")(), "Python learner state"); });
  }
  void restore(const nlohmann::json& state) override {
    py::gil_scoped_acquire gil;
    try {
      object_.attr("restore")(from_json(state));
    } catch (py::error_already_set& e) {
      // The interface's word for a state that does not fit (a resume names it).
      throw std::invalid_argument("the Python learner '" + name_ + "' refused the state: " + e.what());
    }
  }

 private:
  std::string name_;
  py::object object_;
  ParameterSpace space_;
};

// The factories registered from Python, released at interpreter exit (as the Python tasks').
struct PythonLearnerTable {
  std::mutex mutex;
  std::map<std::string, py::object> factories;
};
PythonLearnerTable& python_learners() {
  static auto* t = new PythonLearnerTable;
  return *t;
}

std::unique_ptr<Learner> make_python_learner(const std::string& name, const ConfigNode& node,
                                             const ParameterSpace& space, Seed seed) {
  py::gil_scoped_acquire gil;
  py::object factory;
  {
    PythonLearnerTable& t = python_learners();
    std::lock_guard lock(t.mutex);
    const auto it = t.factories.find(name);
    if (it == t.factories.end())
      throw std::runtime_error("the Python learner '" + name + "' is no longer registered");
    factory = it->second;
  }
  py::dict settings;
  for (const std::string& k : node.keys()) {
    if (k != "name") settings[py::str(k)] = from_yaml(node.at(k).yaml());
  }
  try {
    return std::make_unique<PythonLearner>(name, factory(space, settings, seed.value()), space);
  } catch (py::error_already_set& e) {
    // A factory refuses bad settings by raising: the config names them.
    node.fail("settings the learner '" + name + "' accepts", e.what());
  }
}

}  // namespace

void bind_learn(py::module_& m) {
  py::class_<PyLearner>(m, "Learner",
                        "An ask/tell learner (learn/learner.hpp); made by laylearn.make_learner")
      .def("ask", &PyLearner::ask,
           "One iteration's batch: a list of policies (numpy arrays, every one inside the "
           "space's bounds). The GIL is released while the learner works.")
      .def("tell", &PyLearner::tell, py::arg("scores"),
           "The scores (higher is better) of the batch last asked for, in the order asked")
      .def_property_readonly("annotations", &PyLearner::annotations,
                             "What the learner logs beside each policy of the batch waiting for "
                             "tell() (the policy gradient's perturbation signs); [] when none waits")
      .def_property_readonly("waiting", &PyLearner::waiting, "A batch was asked for and not told")
      .def("recommend", &PyLearner::recommend,
           "The policy the learner would hand over now (the policy gradient's base policy)")
      .def_property_readonly("name", &PyLearner::name)
      .def_property_readonly("settings", &PyLearner::settings,
                             "The learner's settings with their defaults filled in")
      .def_property_readonly("space", &PyLearner::space)
      .def("state", &PyLearner::state,
           "Everything needed to continue exactly (random generator included), as JSON-compatible "
           "Python objects; a batch waiting for tell() is not part of it")
      .def("restore", &PyLearner::restore, py::arg("state"),
           "Continues from what state() gave (ValueError if it does not fit this learner and space)");

  m.def(
      "make_learner",
      [](const std::string& name, const ParameterSpace& space, const py::object& settings,
         const py::handle& seed) {
        py::dict node;
        node["name"] = name;
        if (!settings.is_none()) {
          if (!py::isinstance<py::dict>(settings))
            throw py::type_error("a learner's settings are a dict, not " +
                                 py::repr(settings).cast<std::string>());
          for (const auto& [k, v] : settings.cast<py::dict>()) {
            if (py::str(k).cast<std::string>() == "name")
              throw py::value_error("the learner's name is make_learner's first argument, not a setting");
            node[k] = v;
          }
        }
        const Seed s = seed_arg(seed);
        return PyLearner(make_learner(config_node(node, "make_learner", "learner"), space, s), space);
      },
      py::arg("name"), py::arg("space"), py::arg("settings") = py::none(), py::arg("seed") = 1,
      "The learner `name` (laylearn.learner_names()) over `space` with its settings (the keys of "
      "a config's learner: node but name) and its random stream `seed`. A learning run's learner "
      "has Seed(run_seed).child(layer).child('learner').");
  m.def("learner_names", &learner_names, "The learners a config's learner: node can name");
  m.def(
      "register_learner",
      [](const std::string& name, const py::function& factory) {
        {
          PythonLearnerTable& t = python_learners();
          std::lock_guard lock(t.mutex);
          if (t.factories.count(name) != 0)
            throw py::value_error("register_learner: learner '" + name + "' exists");
          t.factories[name] = factory;
        }
        try {
          register_learner(name, [name](const ConfigNode& node, const ParameterSpace& space, Seed seed) {
            return make_python_learner(name, node, space, seed);
          });
        } catch (...) {
          PythonLearnerTable& t = python_learners();
          std::lock_guard lock(t.mutex);
          t.factories.erase(name);
          throw;
        }
      },
      py::arg("name"), py::arg("factory"),
      "Registers a Python learner under `name` beside the C++ ones: configs name it in "
      "learner:, and learn/run give it the C++ bookkeeping. factory(space, settings: dict, "
      "seed: int) returns an object with ask() (a list of policies, each a sequence or a "
      "(policy, annotations dict) pair), tell(scores), recommend(), settings() (a dict, logged "
      "with every iteration), state() (JSON-compatible, everything needed to continue exactly) "
      "and restore(state); an exception from the factory is an InputError naming the config's "
      "learner node.");
  py::module_::import("atexit").attr("register")(py::cpp_function([] {
    std::map<std::string, py::object> gone;
    PythonLearnerTable& t = python_learners();
    std::lock_guard lock(t.mutex);
    gone.swap(t.factories);
  }));
}

}  // namespace laylearn::python
