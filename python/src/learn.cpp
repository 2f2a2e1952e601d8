// Learners by name, with ask/tell over numpy arrays (learn/registry.hpp, learn/learner.hpp).
#include <pybind11/eigen.h>
#include <pybind11/stl.h>

#include <memory>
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
}

}  // namespace laylearn::python
