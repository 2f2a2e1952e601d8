// The laylearn Python package's extension module, laylearn._laylearn (docs/python.md).
#include <pybind11/pybind11.h>

#include "bindings.hpp"

PYBIND11_MODULE(_laylearn, m) {
  m.doc() = "laylearn's C++ library (the laylearn package wraps it: docs/python.md)";
  laylearn::python::bind_core(m);
  laylearn::python::bind_learn(m);
  laylearn::python::bind_tasks(m);
  laylearn::python::bind_runs(m);
  laylearn::python::bind_robot(m);
  auto robot = m.attr("robot").cast<pybind11::module_>();
  laylearn::python::bind_joints_env(robot);
}
