// The robot's side of the protocol, for robots made of this program's own tasks: `laylearn robot
// serve` over standard input and output, and the serving MPI ranks.
#pragma once

#include <functional>
#include <istream>
#include <map>
#include <memory>
#include <ostream>
#include <string>
#include <vector>

#include "core/config_node.hpp"
#include "core/parameter_space.hpp"
#include "core/task.hpp"
#include "eval/robot_protocol.hpp"

namespace laylearn {

class RobotServer {
 public:
  RobotServer(TaskFactory factory, std::vector<std::string> task_names, std::string robot_name);
  HelloMessage hello() const { return {kRobotProtocolVersion, robot_name_, task_names_}; }
  // Runs one request line, handing each reply line to `emit` as it is ready: one per trial as it
  // finishes, then done; or an error line (a malformed request, a task that cannot be built or
  // whose trial failed). It does not throw for anything the request holds.
  void handle(const std::string& request_line, const std::function<void(const std::string&)>& emit);

 private:
  struct Robot {
    std::unique_ptr<Task> task;
    std::unique_ptr<Worker> worker;
  };
  Robot& robot_for(const RemoteTask& t);

  TaskFactory factory_;
  std::vector<std::string> task_names_;
  std::string robot_name_;
  std::map<std::string, Robot> robots_;  // one task and worker per distinct task and space
};

// The hello line, then one request per input line until end of input; every protocol line goes
// to `write_line` (without its newline) and nowhere else. Returns the exit status (0).
int serve_robot_stream(RobotServer& server, std::istream& in,
                       const std::function<void(const std::string&)>& write_line);

}  // namespace laylearn
