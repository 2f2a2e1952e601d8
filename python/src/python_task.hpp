// Python tasks (python/src/tasks.cpp): what the run wrappers need to know of them.
#pragma once

#include <string>

namespace laylearn::python {

// `name` was registered from Python (laylearn.register_task), so only in-process robots (the
// threads backend) can run it.
bool is_python_task(const std::string& name);

}  // namespace laylearn::python
