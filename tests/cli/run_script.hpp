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

// Runs `python3 scripts/<script> <args>` (args as a shell would split them).
inline ScriptRun run_script(const std::string& script, const std::string& args) {
  const std::string cmd = "python3 " + std::string(LAYLEARN_SOURCE_DIR) + "/scripts/" + script +
                          " " + args + " 2>/dev/null";
  ScriptRun r;
  FILE* p = ::popen(cmd.c_str(), "r");
  if (p == nullptr) return r;
  char buf[4096];
  for (std::size_t n; (n = std::fread(buf, 1, sizeof buf, p)) > 0;) r.out.append(buf, n);
  const int raw = ::pclose(p);
  r.status = WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
  return r;
}

}  // namespace laylearn::testing
