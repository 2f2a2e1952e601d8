// Running the real laylearn program from a test: exit status, stdout, stderr.
#pragma once

#include <fcntl.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <functional>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

namespace laylearn::testing {

struct Finished {
  int status = -1;  // exit status, or -signal when killed
  std::string out, err;
};

inline std::string slurp(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// Starts the program with `args`; stdout and stderr go to `log_stem`.out / .err.
inline pid_t start_program(const std::vector<std::string>& args, const std::string& log_stem) {
  const pid_t pid = ::fork();
  if (pid == 0) {
    const int out = ::open((log_stem + ".out").c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    const int err = ::open((log_stem + ".err").c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    ::dup2(out, 1);
    ::dup2(err, 2);
    std::vector<char*> argv;
    std::string program = LAYLEARN_BINARY;
    argv.push_back(program.data());
    std::vector<std::string> copy = args;
    for (auto& a : copy) argv.push_back(a.data());
    argv.push_back(nullptr);
    ::execv(program.c_str(), argv.data());
    ::_exit(127);
  }
  return pid;
}

inline Finished wait_program(pid_t pid, const std::string& log_stem) {
  int raw = 0;
  ::waitpid(pid, &raw, 0);
  Finished f;
  f.status = WIFEXITED(raw) ? WEXITSTATUS(raw) : -WTERMSIG(raw);
  f.out = slurp(log_stem + ".out");
  f.err = slurp(log_stem + ".err");
  return f;
}

inline Finished run_program(const std::vector<std::string>& args, const std::string& log_stem) {
  return wait_program(start_program(args, log_stem), log_stem);
}

// The complete lines `file` holds now (0 while it does not exist).
inline std::size_t lines_in(const std::filesystem::path& file) {
  const std::string text = slurp(file);
  return static_cast<std::size_t>(std::count(text.begin(), text.end(), '\n'));
}

// Starts the program with `args`, waits until `ready()` holds (polled every millisecond, for at
// most `timeout_ms`), then kills it with SIGKILL. The result's status is -SIGKILL unless the
// program finished first, which the caller asserts against.
inline Finished kill_when(const std::vector<std::string>& args, const std::string& log_stem,
                          const std::function<bool()>& ready, int timeout_ms = 30000) {
  const pid_t pid = start_program(args, log_stem);
  for (int waited = 0; waited < timeout_ms && !ready(); ++waited) {
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
  ::kill(pid, SIGKILL);
  return wait_program(pid, log_stem);
}

// kill_when, once `file` holds at least `lines` complete lines.
inline Finished kill_after_lines(const std::vector<std::string>& args, const std::string& log_stem,
                                 const std::filesystem::path& file, std::size_t lines,
                                 int timeout_ms = 30000) {
  return kill_when(args, log_stem, [&] { return lines_in(file) >= lines; }, timeout_ms);
}

}  // namespace laylearn::testing
