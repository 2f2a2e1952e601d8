// Errors, seeds, parameter spaces and the readers of the files a run writes.
#include <pybind11/eigen.h>
#include <pybind11/numpy.h>
#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>

#include <cmath>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "bindings.hpp"
#include "convert.hpp"
#include "core/config_node.hpp"
#include "core/data_dir.hpp"
#include "core/errors.hpp"
#include "core/jsonl_log.hpp"
#include "core/stop_request.hpp"
#include "eval/command_evaluator.hpp"

namespace laylearn::python {

Seed seed_arg(const py::handle& seed) {
  if (py::isinstance<Seed>(seed)) return seed.cast<Seed>();
  if (py::isinstance<py::bool_>(seed) || !py::isinstance<py::int_>(seed)) {
    throw py::type_error("a seed is an int from 0 to 2**64 - 1 or a laylearn.Seed, not " +
                         py::repr(seed).cast<std::string>());
  }
  try {
    return Seed(seed.cast<std::uint64_t>());
  } catch (const py::cast_error&) {
    throw py::value_error("a seed is an int from 0 to 2**64 - 1, not " +
                          py::repr(seed).cast<std::string>());
  }
}

Policy policy_arg(const ParameterSpace& space, const py::handle& policy) {
  const auto n = static_cast<Eigen::Index>(space.size());
  Policy p(n);
  if (py::isinstance<py::dict>(policy)) {
    const auto d = policy.cast<py::dict>();
    for (std::size_t i = 0; i < space.size(); ++i) {
      const py::str name(space[i].name);
      if (!d.contains(name))
        throw py::value_error("a policy dict names every dimension: '" + space[i].name +
                              "' is missing");
      p[static_cast<Eigen::Index>(i)] = py::float_(d[name]).cast<double>();
    }
    for (const auto& [k, v] : d) {
      const std::string key = py::str(k).cast<std::string>();
      if (!space.index_of(key))
        throw py::value_error("a policy dict names only the space's dimensions: '" + key +
                              "' is not one of them");
    }
  } else {
    const auto a = py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(policy);
    if (!a) {
      throw py::type_error("a policy is a sequence of numbers or a dict {name: value}, not " +
                           py::repr(policy).cast<std::string>());
    }
    if (a.ndim() != 1 || a.shape(0) != n) {
      std::ostringstream s;
      s << "a policy of this space has shape (" << n << ",), not (";
      for (py::ssize_t i = 0; i < a.ndim(); ++i) s << (i ? ", " : "") << a.shape(i);
      s << (a.ndim() == 1 ? ",)" : ")");
      throw py::value_error(s.str());
    }
    for (Eigen::Index i = 0; i < n; ++i) p[i] = a.at(i);
  }
  for (Eigen::Index i = 0; i < n; ++i) {
    if (!std::isfinite(p[i]))
      throw py::value_error("policy value of '" + space[static_cast<std::size_t>(i)].name +
                            "' is not finite");
  }
  return p;
}

namespace {

py::dict dimension_dict(const Dimension& d) {
  py::dict out;
  out["name"] = d.name;
  out["unit"] = d.unit;
  out["initial"] = d.initial;
  out["increment"] = d.increment;
  out["lower"] = d.lower;
  out["upper"] = d.upper;
  return out;
}

std::string read_text(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw InputError(file.string() + ": cannot be read (missing or not a file)");
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

}  // namespace

void bind_core(py::module_& m) {
  auto& input_error = py::register_exception<InputError>(m, "InputError", PyExc_ValueError);
  input_error.doc() =
      "Bad input (a config, policy, space or checkpoint file, or an argument): the message names "
      "the file, the key (and line), what was expected and what was found. A ValueError.";
  py::register_exception<RobotFailure>(m, "RobotFailure", PyExc_RuntimeError);
  py::register_exception<StopRequested>(m, "StopRequested", PyExc_RuntimeError);

  py::class_<Seed>(m, "Seed",
                   "A node of the seed tree (docs/seeding.md): Seed(run).child(layer).child(i)...")
      .def(py::init<std::uint64_t>(), py::arg("value"))
      .def(
          "child",
          [](const Seed& s, const py::handle& label) {
            if (py::isinstance<py::str>(label)) return s.child(label.cast<std::string>());
            if (py::isinstance<py::int_>(label) && !py::isinstance<py::bool_>(label)) {
              try {
                return s.child(label.cast<std::uint64_t>());
              } catch (const py::cast_error&) {
              }
            }
            throw py::type_error("a seed's child label is a str or an int from 0 to 2**64 - 1, not " +
                                 py::repr(label).cast<std::string>());
          },
          py::arg("label"), "The child seed for a label (a str such as a layer name, or an int)")
      .def_property_readonly("value", &Seed::value)
      .def("__int__", &Seed::value)
      .def("__index__", &Seed::value)
      .def("__eq__", [](const Seed& a, const Seed& b) { return a == b; })
      .def("__hash__", [](const Seed& s) { return std::hash<std::uint64_t>{}(s.value()); })
      .def("__repr__", [](const Seed& s) { return "laylearn.Seed(" + std::to_string(s.value()) + ")"; });

  py::class_<ParameterSpace>(m, "ParameterSpace",
                             "Named, bounded dimensions (core/parameter_space.hpp); policies are "
                             "numpy arrays of float64 in the space's order")
      .def(py::init([](const py::object& dims) {
             return ParameterSpace::from_config(config_node(dims, "ParameterSpace", "space"));
           }),
           py::arg("dimensions"),
           "From a list of dicts with keys name, unit (optional), initial, increment, lower, upper")
      .def_static(
          "from_file",
          [](const std::filesystem::path& file) {
            return ParameterSpace::from_config(ConfigNode::load_file(file.string()));
          },
          py::arg("path"), "From a YAML space file (a list of dimensions, e.g. configs/gait-space.yaml)")
      .def("__len__", &ParameterSpace::size)
      .def_property_readonly("names", &ParameterSpace::names)
      .def_property_readonly("dimensions",
                             [](const ParameterSpace& s) {
                               py::list out;
                               for (const Dimension& d : s.dimensions()) out.append(dimension_dict(d));
                               return out;
                             })
      .def("index", [](const ParameterSpace& s, const std::string& name) {
        const auto i = s.index_of(name);
        if (!i) throw py::key_error("no dimension '" + name + "' in the space");
        return *i;
      })
      .def_property_readonly("initial", &ParameterSpace::initial)
      .def_property_readonly("increments", &ParameterSpace::increments)
      .def_property_readonly("lower", &ParameterSpace::lower)
      .def_property_readonly("upper", &ParameterSpace::upper)
      .def("clamp", [](const ParameterSpace& s, const py::handle& p) { return s.clamp(policy_arg(s, p)); })
      .def("contains", [](const ParameterSpace& s, const py::handle& p) { return s.contains(policy_arg(s, p)); })
      .def(
          "to_dict",
          [](const ParameterSpace& s, const py::handle& p) { return from_json(s.to_json(policy_arg(s, p))); },
          py::arg("policy"), "{name: value} (what logs and policy files hold)")
      .def(
          "from_dict",
          [](const ParameterSpace& s, const py::dict& d) {
            return s.from_json(to_json(d, "policy"), "policy");
          },
          py::arg("policy"),
          "A policy from {name: value}: every name, no other, inside the bounds (InputError otherwise)")
      .def("to_list", [](const ParameterSpace& s) { return from_json(s.to_json()); },
           "The whole space as a list of dicts (every field of every dimension)")
      .def("__eq__", [](const ParameterSpace& a, const ParameterSpace& b) { return a == b; })
      .def("__repr__", [](const ParameterSpace& s) {
        std::string names;
        for (const auto& n : s.names()) names += (names.empty() ? "" : ", ") + n;
        return "laylearn.ParameterSpace([" + names + "])";
      });

  m.def(
      "read_jsonl",
      [](const std::filesystem::path& file, const std::string& expected) {
        const std::string text = read_text(file);
        py::list out;
        for_each_jsonl_object<nlohmann::ordered_json>(
            text, file.string(), expected,
            [&](nlohmann::ordered_json j, std::int64_t) { out.append(from_json(j)); });
        return out;
      },
      py::arg("path"), py::arg("expected") = "a JSON object",
      "A JSON-lines log read by the program's one rule: every whole line one JSON object, a torn "
      "last line (no newline) left out; a bad line is an InputError at FILE:N");
  m.def(
      "read_yaml",
      [](const std::filesystem::path& file) {
        return from_yaml(ConfigNode::load_file(file.string()).yaml());
      },
      py::arg("path"), "A YAML file as Python objects (numbers, bools, None, str, lists, dicts)");
  m.def("data_dir", &data_dir,
        "The folder holding models/ and configs/ (docs/library.md, \"Where the data is found\")");
  m.def(
      "dumps",
      [](const py::handle& v) { return to_ordered_json(v, "dumps").dump(); },
      py::arg("value"), "JSON text as the program's logs write it (nlohmann::json's dump)");
}

}  // namespace laylearn::python
