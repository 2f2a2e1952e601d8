#include "eval/robot_server.hpp"

#include <exception>
#include <utility>

namespace laylearn {

RobotServer::RobotServer(TaskFactory factory, std::vector<std::string> task_names,
                         std::string robot_name)
    : factory_(std::move(factory)),
      task_names_(std::move(task_names)),
      robot_name_(std::move(robot_name)) {}

RobotServer::Robot& RobotServer::robot_for(const RemoteTask& t) {
  const std::string key = t.task.dump() + '\n' + t.space.dump() + '\n' + t.config_dir;
  auto it = robots_.find(key);
  if (it != robots_.end()) return it->second;
  const ParameterSpace space =
      ParameterSpace::from_config(json_to_config(t.space, "request.space"));
  Robot r;
  r.task = factory_(json_to_config(t.task, "request.task"), space, t.config_dir);
  r.worker = r.task->make_worker();
  return robots_.emplace(key, std::move(r)).first->second;
}

void RobotServer::handle(const std::string& request_line,
                         const std::function<void(const std::string&)>& emit) {
  RobotReply reply;
  try {
    const EvaluateRequest req = parse_request(request_line);
    reply.id = req.id;
    Robot& robot = robot_for(req.task);
    const Policy policy = robot.task->space().from_json(req.policy, "request.policy");
    const auto trials =
        robot.worker->evaluate(policy, req.trials, req.seed, [&](int k, const TrialOutcome& o) {
          emit(to_line(RobotReply{RobotReply::Kind::trial, req.id, k, o, {}}));
        });
    if (trials.size() != static_cast<std::size_t>(req.trials))
      throw std::logic_error("the task's worker ran the wrong number of trials");
    reply.kind = RobotReply::Kind::done;
  } catch (const std::exception& e) {
    reply.kind = RobotReply::Kind::error;
    reply.message = e.what();
  }
  emit(to_line(reply));
}

int serve_robot_stream(RobotServer& server, std::istream& in,
                       const std::function<void(const std::string&)>& write_line) {
  write_line(to_line(server.hello()));
  for (std::string line; std::getline(in, line);) {
    if (line.empty()) continue;
    server.handle(line, write_line);
  }
  return 0;
}

}  // namespace laylearn
