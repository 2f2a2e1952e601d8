#include "robot/mujoco_warnings.hpp"

#include <mujoco/mujoco.h>

#include <cstdio>
#include <mutex>

namespace laylearn {
namespace {

void to_stderr(const char* msg) {
  // One fputs of the whole line, so that two robots' warnings do not interleave within a line.
  std::fputs((mujoco_warning_line(msg) + "\n").c_str(), stderr);
}

}  // namespace

std::string mujoco_warning_line(const char* msg) {
  return std::string("laylearn: MuJoCo warning: ") + (msg != nullptr ? msg : "");
}

void install_mujoco_warning_handler() {
  static std::once_flag once;
  std::call_once(once, [] {
    if (mju_user_warning == nullptr) mju_user_warning = to_stderr;
  });
}

}  // namespace laylearn
