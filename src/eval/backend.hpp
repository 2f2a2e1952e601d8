// The one place an evaluator backend is chosen (docs/evaluator.md): threads, command or mpi.
// Everything above it sees only the Evaluator interface.
#pragma once

#include <yaml-cpp/yaml.h>

#include <filesystem>
#include <memory>
#include <optional>
#include <ostream>
#include <string>

#include "core/config_node.hpp"
#include "core/parameter_space.hpp"
#include "core/task.hpp"
#include "eval/command_evaluator.hpp"
#include "eval/evaluator.hpp"

namespace laylearn {

enum class BackendKind { threads, command, mpi };

struct BackendConfig {
  BackendKind kind = BackendKind::threads;
  CommandOptions command;  // kind == command; an empty command line means the default
};

std::string backend_name(BackendKind kind);
// "threads", "command" or "mpi"; anything else is an InputError naming `where`.
BackendKind backend_kind(const std::string& name, const std::string& where);

// What a command line says about the backend (--backend, --robot-command, --robot-time-limit,
// --robot-tries), checked in one place for every command that runs trials.
struct BackendOverride {
  std::optional<std::string> backend;        // threads, command or mpi
  std::optional<std::string> robot_command;  // command backend: the command starting one robot
  std::optional<double> robot_time_limit_s;  // command backend: `evaluation_time_limit_s`
  std::optional<int> robot_tries;            // command backend: `tries`
};

// `config` with the override applied: a different backend replaces it with that backend's
// defaults (the same backend keeps the config's settings); the command options need the command
// backend. InputError naming the flag, what it needs and what it got otherwise.
BackendConfig apply_backend_override(BackendConfig config, const BackendOverride& override);

// How many robots a run may use, threads or robot processes: 1 to kMaxRobots, in a config's
// `robots:`, on the command line and from Python alike.
inline constexpr int kMaxRobots = 1024;
// An override of a config's robot count (--robots, or robots= from Python): `robots` itself, or
// an InputError naming --robots.
int robots_override(int robots);

// The config's `backend:` node: a name, or a map {name, command, evaluation_time_limit_s,
// start_time_limit_s, tries} (the last four for `command` only).
BackendConfig read_backend_config(const ConfigNode& node);
// The backend with every default filled in, for the resolved config.
YAML::Node backend_yaml(const BackendConfig& backend);

// This program's own `robot serve`, quoted for the shell.
std::string default_robot_command();

// The evaluator of `backend` for `task` (made from `task_node` and `space`, paths relative to
// `config_dir`). `robots` is the number of threads or robot processes; under mpi it is the
// number of ranks less one, whatever `robots` says. Restarts of robots are noted on `notes`.
std::unique_ptr<Evaluator> make_evaluator(const BackendConfig& backend, const Task& task,
                                          const ConfigNode& task_node, const ParameterSpace& space,
                                          const std::filesystem::path& config_dir, int robots,
                                          std::ostream* notes);

}  // namespace laylearn
