// Where MuJoCo's warnings go. MuJoCo 2.2.2, left to itself, prints a warning on standard output
// and appends it to MUJOCO_LOG.TXT in the working directory: it would interleave with a
// command's --json on stdout and leave a file in the user's folder. The handler installed here
// prints it on standard error instead, one line, "laylearn: MuJoCo warning: ...". What a task
// does about a warning is the task's business (Robot::warnings, docs/acquisition.md).
#pragma once

namespace laylearn {

// Installs the handler once per process, unless the program embedding laylearn has set its own
// (mju_user_warning not null): that one is left in place. RobotModel::load calls it.
void install_mujoco_warning_handler();

}  // namespace laylearn
