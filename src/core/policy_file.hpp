// The policy-file format (docs/policy-file.md): what a learning run leaves in result.yaml and what
// `--policy FILE` and `--gait FILE` read. A YAML map with a required `policy: {name: value}` (every
// parameter of the space, nothing else, inside the bounds) and optional informative keys.
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <utility>
#include <variant>
#include <vector>

#include "core/config_node.hpp"
#include "core/parameter_space.hpp"

namespace laylearn {

// One informative key written after `policy` (task, score, score_unit, trials, ...).
using PolicyFileValue = std::variant<std::string, std::int64_t, double>;
using PolicyFileField = std::pair<std::string, PolicyFileValue>;

// Throws InputError naming the file, the key and line, what was expected and what was found.
Policy read_policy_file(const std::string& path, const ParameterSpace& space);

// A frozen lower-layer policy named by a task setting (`gait:` of ball_acquisition, `lower:` of
// shifted_quadratic): either a policy file's path, relative to `config_dir` or absolute, or the
// policy written inline as a map {parameter: value} (the path-free form a robot on another
// machine can serve, docs/physical-robot.md). `policy` is the {parameter: value} map, still to be
// checked against the lower layer's space; `file` is the policy file read, empty when inline.
struct PolicySetting {
  ConfigNode policy;
  std::string file;
};
// A path that is not an existing file, or a node that is neither a string nor a map, is an
// InputError naming the setting.
PolicySetting read_policy_setting(const ConfigNode& setting,
                                  const std::filesystem::path& config_dir);

// The file's text. Numbers are written in the shortest form that reads back as the same double.
std::string format_policy_file(const ParameterSpace& space, const Policy& policy,
                               const std::vector<PolicyFileField>& info);
// The same for a policy given as {name: value} pairs, in the order given (a lower layer's policy
// read from its file, whose space this program does not hold).
std::string format_policy_file(const std::vector<std::pair<std::string, double>>& policy,
                               const std::vector<PolicyFileField>& info);
// Writes format_policy_file(...) atomically (core/atomic_file.hpp).
void write_policy_file(const std::filesystem::path& path, const ParameterSpace& space,
                       const Policy& policy, const std::vector<PolicyFileField>& info);

}  // namespace laylearn
