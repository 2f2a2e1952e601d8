#include "eval/backend.hpp"

#include <cmath>
#include <sstream>
#include <system_error>

#include "core/errors.hpp"
#include "core/excerpt.hpp"
#include "core/format.hpp"
#include "eval/mpi_evaluator.hpp"
#include "eval/mpi_session.hpp"
#include "eval/robot_protocol.hpp"

namespace laylearn {
namespace {

double positive_seconds(const ConfigNode& node, const std::string& key, double fallback) {
  const auto n = node.get(key);
  if (!n) return fallback;
  const double v = n->as_double();
  if (!(v > 0)) n->fail("a number of seconds > 0");
  return v;
}

std::string number_text(double v) { return fmt_sig(v, 17); }

}  // namespace

std::string backend_name(BackendKind kind) {
  switch (kind) {
    case BackendKind::threads:
      return "threads";
    case BackendKind::command:
      return "command";
    case BackendKind::mpi:
      return "mpi";
  }
  return "threads";
}

BackendKind backend_kind(const std::string& name, const std::string& where) {
  if (name == "threads") return BackendKind::threads;
  if (name == "command") return BackendKind::command;
  if (name == "mpi") return BackendKind::mpi;
  throw InputError("", where, "one of the backends {threads, command, mpi}", quote_input(name));
}

std::string default_robot_command() {
  std::error_code ec;
  const std::filesystem::path self = std::filesystem::read_symlink("/proc/self/exe", ec);
  std::string quoted = "'";
  for (char c : (ec ? std::string("laylearn") : self.string())) {
    if (c == '\'')
      quoted += "'\\''";
    else
      quoted += c;
  }
  return quoted + "' robot serve";
}

BackendConfig read_backend_config(const ConfigNode& node) {
  BackendConfig b;
  if (node.is_scalar()) {
    b.kind = backend_kind(node.as_string(), node.path());
    return b;
  }
  if (!node.is_map()) node.fail("a backend name or a map {name, ...}");
  const ConfigNode name = node.at("name");
  try {
    b.kind = backend_kind(name.as_string(), name.path());
  } catch (const InputError&) {
    name.fail("one of the backends {threads, command, mpi}");
  }
  if (b.kind == BackendKind::command) {
    node.check_keys({"name", "command", "evaluation_time_limit_s", "start_time_limit_s", "tries"});
    b.command.command = node.get_string("command", "");
    b.command.evaluation_time_limit_s =
        positive_seconds(node, "evaluation_time_limit_s", b.command.evaluation_time_limit_s);
    b.command.start_time_limit_s =
        positive_seconds(node, "start_time_limit_s", b.command.start_time_limit_s);
    const std::int64_t tries = node.get_int("tries", b.command.tries);
    if (tries < 1 || tries > 100) node.at("tries").fail("a whole number from 1 to 100");
    b.command.tries = static_cast<int>(tries);
  } else {
    node.check_keys({"name"});
  }
  return b;
}

int robots_override(int robots) {
  if (robots < 1 || robots > kMaxRobots) {
    throw InputError("", "--robots", "a whole number from 1 to " + std::to_string(kMaxRobots),
                     std::to_string(robots));
  }
  return robots;
}

BackendConfig apply_backend_override(BackendConfig config, const BackendOverride& o) {
  if (o.backend) {
    const BackendKind kind = backend_kind(*o.backend, "--backend");
    if (kind != config.kind) config = BackendConfig{kind, {}};
  }
  const bool command_options = o.robot_command || o.robot_time_limit_s || o.robot_tries;
  if (command_options && config.kind != BackendKind::command) {
    throw InputError("", "--robot-command/--robot-time-limit/--robot-tries",
                     "the command backend (--backend command)",
                     "the " + backend_name(config.kind) + " backend");
  }
  if (o.robot_command) config.command.command = *o.robot_command;
  if (o.robot_time_limit_s) {
    if (!(*o.robot_time_limit_s > 0) || !std::isfinite(*o.robot_time_limit_s))
      throw InputError("", "--robot-time-limit", "a number of seconds > 0",
                       number_text(*o.robot_time_limit_s));
    config.command.evaluation_time_limit_s = *o.robot_time_limit_s;
  }
  if (o.robot_tries) {
    if (*o.robot_tries < 1 || *o.robot_tries > 100)
      throw InputError("", "--robot-tries", "a whole number from 1 to 100",
                       std::to_string(*o.robot_tries));
    config.command.tries = *o.robot_tries;
  }
  return config;
}

YAML::Node backend_yaml(const BackendConfig& b) {
  YAML::Node out(YAML::NodeType::Map);
  out["name"] = backend_name(b.kind);
  if (b.kind == BackendKind::command) {
    out["command"] = b.command.command.empty() ? default_robot_command() : b.command.command;
    out["evaluation_time_limit_s"] = number_text(b.command.evaluation_time_limit_s);
    out["start_time_limit_s"] = number_text(b.command.start_time_limit_s);
    out["tries"] = std::to_string(b.command.tries);
  }
  out.SetStyle(YAML::EmitterStyle::Flow);
  return out;
}

std::unique_ptr<Evaluator> make_evaluator(const BackendConfig& backend, const Task& task,
                                          const ConfigNode& task_node, const ParameterSpace& space,
                                          const std::filesystem::path& config_dir, int robots,
                                          std::ostream* notes) {
  switch (backend.kind) {
    case BackendKind::threads:
      return std::make_unique<ThreadEvaluator>(task, robots);
    case BackendKind::command: {
      CommandOptions o = backend.command;
      if (o.command.empty()) o.command = default_robot_command();
      // The command is code (a config that names one runs it): say what is about to run.
      if (notes) {
        *notes << "starting " << robots << (robots == 1 ? " robot" : " robots")
               << " (command backend), each with: /bin/sh -c " << o.command << std::endl;
      }
      return std::make_unique<CommandEvaluator>(
          task, make_remote_task(task_node, space, config_dir), robots, o, notes);
    }
    case BackendKind::mpi: {
      MpiSession* s = MpiSession::current();
      if (!s || s->size() < 2) {
        throw InputError("", "backend",
                         "mpi under mpirun with at least 2 ranks (mpirun -np N "
                         "laylearn learn ... --backend mpi: rank 0 learns, N-1 robots)",
                         s ? "1 rank" : "a program not started by mpirun");
      }
      return std::make_unique<MpiEvaluator>(task, make_remote_task(task_node, space, config_dir),
                                            *s);
    }
  }
  return nullptr;
}

}  // namespace laylearn
