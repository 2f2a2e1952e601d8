// Reading a learner's settings from its config node: each reader names the key, the accepted
// range and what was found in the InputError it throws.
#pragma once

#include <string>
#include <vector>

#include "core/config_node.hpp"

namespace laylearn {

// A whole number >= min_value (the key optional, `fallback` when absent).
int setting_count(const ConfigNode& node, const char* key, int fallback, int min_value);
// A finite number in [lo, hi], or in (lo, hi] when lo_open.
double setting_number(const ConfigNode& node, const char* key, double fallback, double lo,
                      double hi, bool lo_open = false);
// One of `choices`.
std::string setting_choice(const ConfigNode& node, const char* key, const std::string& fallback,
                           const std::vector<std::string>& choices);

}  // namespace laylearn
