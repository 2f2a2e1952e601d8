#include "convert.hpp"

#include <charconv>
#include <cmath>
#include <cstdint>
#include <memory>
#include <regex>

namespace laylearn::python {
namespace {

std::string at(const std::string& where, const std::string& path) {
  return path.empty() ? where : where + " at " + path;
}

template <class Json>
Json to_json_at(const py::handle& v, const std::string& where, const std::string& path) {
  if (v.is_none()) return nullptr;
  if (py::isinstance<py::bool_>(v)) return v.cast<bool>();
  if (py::isinstance<py::int_>(v)) {
    // Python ints are unbounded: a value beyond 64 bits is refused, not wrapped.
    try {
      return v.cast<std::int64_t>();
    } catch (const py::cast_error&) {
    }
    try {
      return v.cast<std::uint64_t>();
    } catch (const py::cast_error&) {
    }
    throw py::value_error(at(where, path) + ": an integer beyond 64 bits");
  }
  if (py::isinstance<py::float_>(v)) {
    const double d = v.cast<double>();
    if (!std::isfinite(d)) throw py::value_error(at(where, path) + ": a non-finite number");
    return d;
  }
  if (py::isinstance<py::str>(v)) return v.cast<std::string>();
  // numpy scalars and 0-d arrays arrive through __index__ or __float__.
  if (py::hasattr(v, "dtype") && py::hasattr(v, "item") && py::hasattr(v, "ndim") &&
      v.attr("ndim").cast<int>() == 0) {
    return to_json_at<Json>(v.attr("item")(), where, path);
  }
  if (py::isinstance<py::dict>(v)) {
    Json out = Json::object();
    const py::dict d = v.cast<py::dict>();
    for (const std::pair<py::handle, py::handle> kv : d) {
      const py::handle k = kv.first, item = kv.second;
      if (!py::isinstance<py::str>(k))
        throw py::type_error(at(where, path) + ": a dict key that is not a str (" +
                             py::repr(k).cast<std::string>() + ")");
      const std::string key = k.cast<std::string>();
      out[key] = to_json_at<Json>(item, where, path.empty() ? key : path + "." + key);
    }
    return out;
  }
  if (py::isinstance<py::list>(v) || py::isinstance<py::tuple>(v) ||
      (py::hasattr(v, "tolist") && py::hasattr(v, "ndim"))) {
    const py::object seq = py::hasattr(v, "tolist") && !py::isinstance<py::list>(v) &&
                                   !py::isinstance<py::tuple>(v)
                               ? v.attr("tolist")()
                               : py::reinterpret_borrow<py::object>(v);
    Json out = Json::array();
    std::size_t i = 0;
    for (const auto& item : seq) {
      out.push_back(to_json_at<Json>(item, where, path + "[" + std::to_string(i++) + "]"));
    }
    return out;
  }
  throw py::type_error(at(where, path) + ": a " +
                       py::str(py::type::handle_of(v).attr("__name__")).cast<std::string>() +
                       ", which is not JSON (None, bool, int, float, str, list or dict)");
}

YAML::Node to_yaml_at(const py::handle& v, const std::string& where, const std::string& path) {
  if (v.is_none()) return YAML::Node(YAML::NodeType::Null);
  if (py::isinstance<py::bool_>(v)) return YAML::Node(v.cast<bool>() ? "true" : "false");
  if (py::isinstance<py::int_>(v)) return YAML::Node(py::str(v).cast<std::string>());
  if (py::isinstance<py::float_>(v)) {
    const double d = v.cast<double>();
    if (!std::isfinite(d)) throw py::value_error(at(where, path) + ": a non-finite number");
    return YAML::Node(py::repr(v).cast<std::string>());
  }
  if (py::isinstance<py::str>(v)) {
    YAML::Node n(v.cast<std::string>());
    n.SetTag("!");  // a string, whatever it looks like (as a quoted YAML scalar)
    return n;
  }
  if (py::hasattr(v, "dtype") && py::hasattr(v, "item") && py::hasattr(v, "ndim") &&
      v.attr("ndim").cast<int>() == 0) {
    return to_yaml_at(v.attr("item")(), where, path);
  }
  if (py::isinstance<py::dict>(v)) {
    YAML::Node out(YAML::NodeType::Map);
    for (const auto& [k, item] : v.cast<py::dict>()) {
      if (!py::isinstance<py::str>(k))
        throw py::type_error(at(where, path) + ": a dict key that is not a str (" +
                             py::repr(k).cast<std::string>() + ")");
      const std::string key = k.cast<std::string>();
      out[key] = to_yaml_at(item, where, path.empty() ? key : path + "." + key);
    }
    return out;
  }
  if (py::isinstance<py::list>(v) || py::isinstance<py::tuple>(v) ||
      (py::hasattr(v, "tolist") && py::hasattr(v, "ndim"))) {
    const py::object seq = py::hasattr(v, "tolist") && !py::isinstance<py::list>(v) &&
                                   !py::isinstance<py::tuple>(v)
                               ? v.attr("tolist")()
                               : py::reinterpret_borrow<py::object>(v);
    YAML::Node out(YAML::NodeType::Sequence);
    std::size_t i = 0;
    for (const auto& item : seq) {
      out.push_back(to_yaml_at(item, where, path + "[" + std::to_string(i++) + "]"));
    }
    return out;
  }
  throw py::type_error(at(where, path) + ": a " +
                       py::str(py::type::handle_of(v).attr("__name__")).cast<std::string>() +
                       ", which is not a config value (None, bool, int, float, str, list or dict)");
}

}  // namespace

nlohmann::json to_json(const py::handle& value, const std::string& where) {
  return to_json_at<nlohmann::json>(value, where, "");
}

nlohmann::ordered_json to_ordered_json(const py::handle& value, const std::string& where) {
  return to_json_at<nlohmann::ordered_json>(value, where, "");
}

template <class Json>
py::object from_json(const Json& j) {
  switch (j.type()) {
    case Json::value_t::null:
    case Json::value_t::discarded:
      return py::none();
    case Json::value_t::boolean:
      return py::bool_(j.template get<bool>());
    case Json::value_t::number_integer:
      return py::int_(j.template get<std::int64_t>());
    case Json::value_t::number_unsigned:
      return py::int_(j.template get<std::uint64_t>());
    case Json::value_t::number_float:
      return py::float_(j.template get<double>());
    case Json::value_t::string:
      return py::str(j.template get_ref<const std::string&>());
    case Json::value_t::array: {
      py::list out;
      for (const auto& item : j) out.append(from_json(item));
      return out;
    }
    case Json::value_t::object: {
      py::dict out;
      for (const auto& [k, item] : j.items()) out[py::str(k)] = from_json(item);
      return out;
    }
    case Json::value_t::binary:
      break;
  }
  throw py::type_error("a binary JSON value has no Python form here");
}

template py::object from_json(const nlohmann::json&);
template py::object from_json(const nlohmann::ordered_json&);

YAML::Node to_yaml(const py::handle& value, const std::string& where) {
  return to_yaml_at(value, where, "");
}

py::object from_yaml(const YAML::Node& node) {
  if (!node.IsDefined() || node.IsNull()) return py::none();
  if (node.IsSequence()) {
    py::list out;
    for (const auto& item : node) out.append(from_yaml(item));
    return out;
  }
  if (node.IsMap()) {
    py::dict out;
    for (const auto& kv : node) out[py::str(kv.first.as<std::string>())] = from_yaml(kv.second);
    return out;
  }
  const std::string& s = node.Scalar();
  if (node.Tag() == "!") return py::str(s);  // quoted: a string
  static const std::regex integer(R"([-+]?[0-9]+)");
  static const std::regex floating(R"([-+]?(\.[0-9]+|[0-9]+(\.[0-9]*)?)([eE][-+]?[0-9]+)?)");
  if (std::regex_match(s, integer)) return py::module_::import("builtins").attr("int")(s);
  if (std::regex_match(s, floating)) return py::float_(std::stod(s));
  if (s == "true" || s == "True" || s == "TRUE") return py::bool_(true);
  if (s == "false" || s == "False" || s == "FALSE") return py::bool_(false);
  if (s == "null" || s == "Null" || s == "NULL" || s == "~") return py::none();
  if (s == ".inf" || s == "+.inf" || s == ".Inf") return py::float_(INFINITY);
  if (s == "-.inf" || s == "-.Inf") return py::float_(-INFINITY);
  if (s == ".nan" || s == ".NaN") return py::float_(NAN);
  return py::str(s);
}

ConfigNode config_node(const py::handle& value, const std::string& source,
                       const std::string& path) {
  return ConfigNode(to_yaml(value, source), std::make_shared<const std::string>(source), path);
}

}  // namespace laylearn::python
