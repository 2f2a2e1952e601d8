// Running one of scripts/*.py from a test: exit status and stdout (stderr is dropped).
#pragma once

#include <sys/wait.h>

#include <cstdio>
#include <string>

namespace laylearn::testing {

struct ScriptRun {
  int status = -1;  // exit status, -1 if the script did not exit normally
  std::string out;
};

// Runs a shell command; its exit status and stdout.
inline ScriptRun run_command(const std::string& cmd) {
  ScriptRun r;
  FILE* p = ::popen(cmd.c_str(), "r");
  if (p == nullptr) return r;
  char buf[4096];
  for (std::size_t n; (n = std::fread(buf, 1, sizeof buf, p)) > 0;) r.out.append(buf, n);
  const int raw = ::pclose(p);
  r.status = WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
  return r;
}

// Runs `<python> scripts/<script> <args>` (args as a shell would split them), <python> the
// interpreter tests/CMakeLists.txt chose (LAYLEARN_SCRIPT_PYTHON).
inline ScriptRun run_script(const std::string& script, const std::string& args) {
  return run_command(std::string(LAYLEARN_SCRIPT_PYTHON) + " " + LAYLEARN_SOURCE_DIR + "/scripts/" +
                     script + " " + args + " 2>/dev/null");
}

// Runs `<python> -c <code>`; the code must not hold a double quote.
inline ScriptRun run_python(const std::string& code) {
  return run_command(std::string(LAYLEARN_SCRIPT_PYTHON) + " -c \"" + code + "\" 2>/dev/null");
}

}  // namespace laylearn::testing
