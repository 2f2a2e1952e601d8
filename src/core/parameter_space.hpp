// Named, bounded parameter dimensions and policies (points in them).
#pragma once

#include <Eigen/Core>
#include <nlohmann/json.hpp>

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "core/config_node.hpp"

namespace laylearn {

// One tunable parameter, in the units the paper uses (mm, deg, cm, s, a factor).
struct Dimension {
  std::string name;
  std::string unit;
  double initial = 0;
  double increment = 0;  // epsilon: the policy gradient's perturbation size, > 0
  double lower = 0;
  double upper = 0;
};

// A policy: one value per dimension of a space, in the space's order.
using Policy = Eigen::VectorXd;

// An ordered list of dimensions. Invariants (checked on construction): at least one dimension,
// unique non-empty names, finite numbers, increment > 0, lower <= initial <= upper.
class ParameterSpace {
 public:
  ParameterSpace() = default;
  explicit ParameterSpace(std::vector<Dimension> dims);  // throws std::invalid_argument

  // A YAML list of maps with keys name, unit, initial, increment, lower, upper (unit optional).
  static ParameterSpace from_config(const ConfigNode& list);

  std::size_t size() const { return dims_.size(); }
  const Dimension& operator[](std::size_t i) const { return dims_[i]; }
  const std::vector<Dimension>& dimensions() const { return dims_; }
  std::optional<std::size_t> index_of(const std::string& name) const;
  std::vector<std::string> names() const;

  Policy initial() const;
  Eigen::VectorXd increments() const;
  Eigen::VectorXd lower() const;
  Eigen::VectorXd upper() const;
  Policy clamp(const Policy& p) const;
  bool contains(const Policy& p) const;

  // {name: value} for logs and policy files, and back. from_json/policy_from_config demand every name,
  // refuse unknown ones and values outside the bounds.
  nlohmann::json to_json(const Policy& p) const;
  // The same in the space's order (for output a person reads).
  nlohmann::ordered_json to_ordered_json(const Policy& p) const;
  Policy from_json(const nlohmann::json& j, const std::string& source) const;
  Policy policy_from_config(const ConfigNode& map) const;

  // {name: x} of each dimension's increment, and {name: [lower, upper]}.
  nlohmann::json increments_json() const;
  nlohmann::json bounds_json() const;
  nlohmann::json to_json() const;  // the whole space, every field of every dimension

  bool operator==(const ParameterSpace& o) const;

 private:
  std::vector<Dimension> dims_;
};

// The list of dimensions a config gives under `parent`, as `space:` (inline) or `space_file:` (a
// file, relative to `dir`): exactly one of the two, else an InputError (`neither`: what the error
// for neither says was expected).
ConfigNode space_setting(const ConfigNode& parent, const std::filesystem::path& dir,
                         const std::string& neither);

}  // namespace laylearn
