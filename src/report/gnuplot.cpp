#include "report/gnuplot.hpp"

#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <sstream>
#include <string>

extern char** environ;

namespace laylearn {
namespace fs = std::filesystem;

namespace {

// `name` on PATH, or "" when no directory of PATH holds an executable of that name.
fs::path on_path(const std::string& name) {
  const char* path = std::getenv("PATH");
  std::istringstream dirs(path ? path : "");
  for (std::string d; std::getline(dirs, d, ':');) {
    if (d.empty()) continue;
    const fs::path candidate = fs::path(d) / name;
    if (::access(candidate.c_str(), X_OK) == 0) return candidate;
  }
  return {};
}

}  // namespace

std::string gnuplot_quoted(const std::string& s) {
  std::string out = "'";
  for (char c : s) {
    if (c == '\'')
      out += "''";
    else if (c != '\n')
      out += c;
  }
  return out + "'";
}

fs::path gnuplot_program() {
  const char* from_env = std::getenv("LAYLEARN_GNUPLOT");
  if (from_env != nullptr && *from_env != '\0') {
    const std::string p = from_env;
    if (p.find('/') != std::string::npos) return p;
    if (fs::path found = on_path(p); !found.empty()) return found;
    throw PlotError("LAYLEARN_GNUPLOT names '" + p + "', which is not on PATH");
  }
  if (fs::path found = on_path("gnuplot"); !found.empty()) return found;
  throw PlotError(
      "gnuplot not found on PATH: the plots are drawn with it (Debian: apt-get install "
      "gnuplot-nox)");
}

void run_gnuplot(const fs::path& program, const fs::path& script, const fs::path& dir) {
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, 1, "/dev/null", O_WRONLY, 0);
  posix_spawn_file_actions_addchdir_np(&actions, dir.c_str());
  std::string prog = program.string(), arg = script.string();
  char* argv[] = {prog.data(), arg.data(), nullptr};
  pid_t pid = 0;
  const int rc = ::posix_spawn(&pid, prog.c_str(), &actions, nullptr, argv, environ);
  posix_spawn_file_actions_destroy(&actions);
  if (rc != 0) {
    throw PlotError("cannot run " + prog + " (" + std::strerror(rc) +
                    "): install Debian's gnuplot-nox");
  }
  int raw = 0;
  while (::waitpid(pid, &raw, 0) < 0) {
    if (errno != EINTR) throw PlotError("gnuplot: waitpid failed");
  }
  if (!WIFEXITED(raw) || WEXITSTATUS(raw) != 0) {
    throw PlotError(prog + " failed (" +
                    (WIFEXITED(raw) ? "exit status " + std::to_string(WEXITSTATUS(raw))
                                    : "signal " + std::to_string(WTERMSIG(raw))) +
                    ") on " + (dir / script).string());
  }
}

}  // namespace laylearn
