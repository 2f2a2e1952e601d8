// Conversions between Python objects and the library's JSON and YAML values (python/src/).
#pragma once

#include <pybind11/pybind11.h>
#include <yaml-cpp/yaml.h>

#include <nlohmann/json.hpp>

#include <string>

#include "core/config_node.hpp"

namespace laylearn::python {

namespace py = pybind11;

// None, bool, int, float, str, list/tuple and dict with str keys, as JSON; anything else (a set,
// a non-str key, a non-finite float, an int beyond 64 bits) is a TypeError or ValueError naming
// `where` and the offending path.
nlohmann::json to_json(const py::handle& value, const std::string& where);
// The same keeping the dicts' key order.
nlohmann::ordered_json to_ordered_json(const py::handle& value, const std::string& where);
// JSON as Python objects: objects are dicts (in the JSON's key order), arrays lists.
// Instantiated for nlohmann::json and nlohmann::ordered_json.
template <class Json>
py::object from_json(const Json& value);

// A Python value as YAML, for the library's config readers: floats written in their shortest
// round-trip form (repr), bools as true/false, None as null.
YAML::Node to_yaml(const py::handle& value, const std::string& where);
// A YAML node as Python objects: scalars that read as YAML 1.2 core numbers or booleans become
// int, float or bool; null becomes None; everything else a str.
py::object from_yaml(const YAML::Node& node);

// A ConfigNode over a Python value: errors name `source` as the file and `path` as the key.
ConfigNode config_node(const py::handle& value, const std::string& source, const std::string& path);

}  // namespace laylearn::python
