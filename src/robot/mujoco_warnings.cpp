#include "robot/mujoco_warnings.hpp"

#include <mujoco/mujoco.h>

#include <cstdio>
#include <mutex>
#include <string>

namespace laylearn {
namespace {

void to_stderr(const char* msg) {
  // One fputs of the whole line, so that two robots' warnings do not interleave within a line.
  const std::string line = std::string("laylearn: MuJoCo warning: ") + (msg ? msg : "") + "\n";
  std::fputs(line.c_str(), stderr);
}

}  // namespace

void install_mujoco_warning_handler() {
  static std::once_flag once;
  std::call_once(once, [] {
    if (mju_user_warning == nullptr) mju_user_warning = to_stderr;
  });
}

}  // namespace laylearn
