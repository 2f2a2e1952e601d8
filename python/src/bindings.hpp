// The parts of the _laylearn extension module (python/src/), each adding its classes and
// functions to the module.
#pragma once

#include <pybind11/pybind11.h>

#include <cstdint>

#include "core/parameter_space.hpp"
#include "core/seed.hpp"

namespace laylearn::python {

namespace py = pybind11;

void bind_core(py::module_& m);    // errors, Seed, ParameterSpace, JSON/YAML readers
void bind_learn(py::module_& m);   // learners by name (learn/registry.hpp)
void bind_tasks(py::module_& m);   // tasks by name, Python tasks (tasks/task_registry.hpp)
void bind_runs(py::module_& m);    // learn, run (runs/learning_run.hpp, layered/stack.hpp)
void bind_robot(py::module_& m);   // laylearn.robot: the simulated ERS-7 (src/robot/)
void bind_joints_env(py::module_& robot);  // laylearn.robot's steps for Ers7Joints-v0

// A seed argument: an int (0 to 2^64 - 1) or a laylearn.Seed.
Seed seed_arg(const py::handle& seed);
// A policy argument: a sequence of numbers, one per dimension of `space` (a numpy array, a list),
// or a dict {name: value} naming every dimension; anything else is a ValueError saying why.
Policy policy_arg(const ParameterSpace& space, const py::handle& policy);

}  // namespace laylearn::python
