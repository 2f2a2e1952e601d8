#include "core/parameter_space.hpp"

#include <cmath>
#include <set>
#include <stdexcept>

#include "core/errors.hpp"
#include "core/excerpt.hpp"
#include "core/format.hpp"

namespace laylearn {

namespace {
void validate(const std::vector<Dimension>& dims) {
  if (dims.empty()) throw std::invalid_argument("a parameter space needs at least one dimension");
  std::set<std::string> seen;
  for (const auto& d : dims) {
    if (d.name.empty()) throw std::invalid_argument("a dimension has an empty name");
    if (!seen.insert(d.name).second) {
      throw std::invalid_argument("the dimension name '" + d.name + "' appears twice");
    }
    for (double v : {d.initial, d.increment, d.lower, d.upper}) {
      if (!std::isfinite(v)) throw std::invalid_argument("dimension '" + d.name + "' has a non-finite number");
    }
    if (!(d.increment > 0)) {
      throw std::invalid_argument("dimension '" + d.name + "' needs increment > 0, has " + fmt_num(d.increment));
    }
    if (!(d.lower <= d.initial && d.initial <= d.upper)) {
      throw std::invalid_argument("dimension '" + d.name + "' needs lower <= initial <= upper, has " +
                                  fmt_num(d.lower) + " <= " + fmt_num(d.initial) + " <= " + fmt_num(d.upper));
    }
  }
}
}  // namespace

ParameterSpace::ParameterSpace(std::vector<Dimension> dims) : dims_(std::move(dims)) { validate(dims_); }

ParameterSpace ParameterSpace::from_config(const ConfigNode& list) {
  std::vector<Dimension> dims;
  std::set<std::string> seen;
  if (!list.is_list()) list.fail("a list of dimensions (maps with name, initial, increment, lower, upper)");
  for (const ConfigNode& item : list.items()) {
    item.check_keys({"name", "unit", "initial", "increment", "lower", "upper"});
    Dimension d;
    d.name = item.at("name").as_string();
    if (d.name.empty()) item.at("name").fail("a non-empty name");
    if (!seen.insert(d.name).second) item.at("name").fail("a name not used before", quote_input(d.name) + " again");
    d.unit = item.get_string("unit", "");
    d.initial = item.at("initial").as_double();
    d.increment = item.at("increment").as_double();
    d.lower = item.at("lower").as_double();
    d.upper = item.at("upper").as_double();
    if (!(d.increment > 0)) item.at("increment").fail("a number > 0");
    if (!(d.lower <= d.upper)) {
      item.at("upper").fail("a number >= lower (" + fmt_num(d.lower) + ")");
    }
    if (!(d.lower <= d.initial && d.initial <= d.upper)) {
      item.at("initial").fail("a number within [" + fmt_num(d.lower) + ", " + fmt_num(d.upper) + "]");
    }
    dims.push_back(std::move(d));
  }
  if (dims.empty()) list.fail("at least one dimension", "an empty list");
  return ParameterSpace(std::move(dims));
}

std::optional<std::size_t> ParameterSpace::index_of(const std::string& name) const {
  for (std::size_t i = 0; i < dims_.size(); ++i) {
    if (dims_[i].name == name) return i;
  }
  return std::nullopt;
}

std::vector<std::string> ParameterSpace::names() const {
  std::vector<std::string> out;
  for (const auto& d : dims_) out.push_back(d.name);
  return out;
}

Policy ParameterSpace::initial() const {
  Policy p(static_cast<Eigen::Index>(size()));
  for (std::size_t i = 0; i < size(); ++i) p[static_cast<Eigen::Index>(i)] = dims_[i].initial;
  return p;
}
Eigen::VectorXd ParameterSpace::increments() const {
  Eigen::VectorXd p(static_cast<Eigen::Index>(size()));
  for (std::size_t i = 0; i < size(); ++i) p[static_cast<Eigen::Index>(i)] = dims_[i].increment;
  return p;
}
Eigen::VectorXd ParameterSpace::lower() const {
  Eigen::VectorXd p(static_cast<Eigen::Index>(size()));
  for (std::size_t i = 0; i < size(); ++i) p[static_cast<Eigen::Index>(i)] = dims_[i].lower;
  return p;
}
Eigen::VectorXd ParameterSpace::upper() const {
  Eigen::VectorXd p(static_cast<Eigen::Index>(size()));
  for (std::size_t i = 0; i < size(); ++i) p[static_cast<Eigen::Index>(i)] = dims_[i].upper;
  return p;
}

Policy ParameterSpace::clamp(const Policy& p) const { return p.cwiseMax(lower()).cwiseMin(upper()); }

bool ParameterSpace::contains(const Policy& p) const {
  if (static_cast<std::size_t>(p.size()) != size()) return false;
  for (std::size_t i = 0; i < size(); ++i) {
    const double v = p[static_cast<Eigen::Index>(i)];
    if (!std::isfinite(v) || v < dims_[i].lower || v > dims_[i].upper) return false;
  }
  return true;
}

nlohmann::ordered_json ParameterSpace::to_ordered_json(const Policy& p) const {
  nlohmann::ordered_json j = nlohmann::ordered_json::object();
  for (std::size_t i = 0; i < size(); ++i) j[dims_[i].name] = p[static_cast<Eigen::Index>(i)];
  return j;
}

nlohmann::json ParameterSpace::to_json(const Policy& p) const {
  nlohmann::json j = nlohmann::json::object();
  for (std::size_t i = 0; i < size(); ++i) j[dims_[i].name] = p[static_cast<Eigen::Index>(i)];
  return j;
}

Policy ParameterSpace::from_json(const nlohmann::json& j, const std::string& source) const {
  if (!j.is_object()) throw InputError(source, "", "an object of parameter values", j.type_name());
  for (const auto& [key, value] : j.items()) {
    if (!index_of(key)) {
      throw InputError(source, key, "one of the parameters {" + join(names(), ", ") + "}", "an unknown parameter");
    }
  }
  Policy p(static_cast<Eigen::Index>(size()));
  for (std::size_t i = 0; i < size(); ++i) {
    const auto& d = dims_[i];
    if (!j.contains(d.name)) throw InputError(source, d.name, "a value", "nothing (the parameter is missing)");
    const auto& v = j.at(d.name);
    if (!v.is_number()) throw InputError(source, d.name, "a number", v.dump());
    const double x = v.get<double>();
    if (!std::isfinite(x) || x < d.lower || x > d.upper) {
      throw InputError(source, d.name, "a number within [" + fmt_num(d.lower) + ", " + fmt_num(d.upper) + "]",
                       fmt_num(x));
    }
    p[static_cast<Eigen::Index>(i)] = x;
  }
  return p;
}

Policy ParameterSpace::policy_from_config(const ConfigNode& map) const {
  map.check_keys(names());
  Policy p(static_cast<Eigen::Index>(size()));
  for (std::size_t i = 0; i < size(); ++i) {
    const auto& d = dims_[i];
    ConfigNode v = map.at(d.name);
    const double x = v.as_double();
    if (x < d.lower || x > d.upper) {
      v.fail("a number within [" + fmt_num(d.lower) + ", " + fmt_num(d.upper) + "]");
    }
    p[static_cast<Eigen::Index>(i)] = x;
  }
  return p;
}

nlohmann::json ParameterSpace::increments_json() const {
  nlohmann::json j = nlohmann::json::object();
  for (const auto& d : dims_) j[d.name] = d.increment;
  return j;
}

nlohmann::json ParameterSpace::bounds_json() const {
  nlohmann::json j = nlohmann::json::object();
  for (const auto& d : dims_) j[d.name] = {d.lower, d.upper};
  return j;
}

nlohmann::json ParameterSpace::to_json() const {
  nlohmann::json list = nlohmann::json::array();
  for (const auto& d : dims_) {
    list.push_back({{"name", d.name}, {"unit", d.unit}, {"initial", d.initial}, {"increment", d.increment},
                    {"lower", d.lower}, {"upper", d.upper}});
  }
  return list;
}

bool ParameterSpace::operator==(const ParameterSpace& o) const { return to_json() == o.to_json(); }

ConfigNode space_setting(const ConfigNode& parent, const std::filesystem::path& dir,
                         const std::string& neither) {
  const auto inline_space = parent.get("space");
  const auto space_file = parent.get("space_file");
  if (inline_space && space_file) space_file->fail("either space or space_file, not both", "both");
  if (inline_space) return *inline_space;
  if (!space_file) parent.fail(neither, "neither");
  return ConfigNode::load_file(
      space_file->as_existing_file(dir, "an existing parameter space file (relative to the config)")
          .string());
}

}  // namespace laylearn
