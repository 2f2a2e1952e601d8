#include "core/policy_file.hpp"

#include <nlohmann/json.hpp>

#include <cmath>
#include <stdexcept>

#include "core/atomic_file.hpp"
#include "core/config_node.hpp"
#include "core/format.hpp"

namespace laylearn {
namespace {

bool plain_key(const std::string& s) {
  if (s.empty()) return false;
  for (char c : s) {
    const bool ok = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') ||
                    c == '_' || c == '-' || c == '.';
    if (!ok) return false;
  }
  return true;
}

// A JSON string is a valid YAML double-quoted scalar, escapes included.
std::string key_text(const std::string& s) { return plain_key(s) ? s : nlohmann::json(s).dump(); }

std::string number_text(double v) {
  if (std::isnan(v)) return ".nan";
  if (std::isinf(v)) return v > 0 ? ".inf" : "-.inf";
  return fmt_num(v);
}

std::string value_text(const PolicyFileValue& v) {
  if (const auto* s = std::get_if<std::string>(&v)) return nlohmann::json(*s).dump();
  if (const auto* i = std::get_if<std::int64_t>(&v)) return std::to_string(*i);
  return number_text(std::get<double>(v));
}

}  // namespace

Policy read_policy_file(const std::string& path, const ParameterSpace& space) {
  const ConfigNode root = ConfigNode::load_file(path);
  root.expect_map();
  return space.policy_from_config(root.at("policy"));
}

PolicySetting read_policy_setting(const ConfigNode& setting,
                                  const std::filesystem::path& config_dir) {
  if (setting.is_map()) return {setting, ""};
  if (!setting.is_scalar()) {
    setting.fail("a policy file's path or the policy inline, a map {parameter: value}");
  }
  const std::filesystem::path file = setting.as_existing_file(
      config_dir, "an existing policy file (relative to " + config_dir.string() +
                      " or absolute) or the policy inline, a map {parameter: value}");
  const ConfigNode root = ConfigNode::load_file(file.string());
  root.expect_map();
  const ConfigNode policy = root.at("policy");
  policy.expect_map();
  return {policy, file.string()};
}

std::string format_policy_file(const ParameterSpace& space, const Policy& policy,
                               const std::vector<PolicyFileField>& info) {
  if (static_cast<std::size_t>(policy.size()) != space.size()) {
    throw std::invalid_argument("format_policy_file: the policy does not fit the space");
  }
  std::vector<std::pair<std::string, double>> named;
  for (std::size_t i = 0; i < space.size(); ++i) {
    named.emplace_back(space[i].name, policy[static_cast<Eigen::Index>(i)]);
  }
  return format_policy_file(named, info);
}

std::string format_policy_file(const std::vector<std::pair<std::string, double>>& policy,
                               const std::vector<PolicyFileField>& info) {
  std::string out = "policy:\n";
  for (const auto& [name, v] : policy) {
    if (!std::isfinite(v)) throw std::invalid_argument("format_policy_file: a non-finite value");
    out += "  " + key_text(name) + ": " + fmt_num(v) + "\n";
  }
  for (const auto& [key, value] : info) {
    if (key == "policy") throw std::invalid_argument("format_policy_file: 'policy' given twice");
    out += key_text(key) + ": " + value_text(value) + "\n";
  }
  return out;
}

void write_policy_file(const std::filesystem::path& path, const ParameterSpace& space,
                       const Policy& policy, const std::vector<PolicyFileField>& info) {
  write_file_atomically(path, format_policy_file(space, policy, info));
}

}  // namespace laylearn
