#include "learn/learner_settings.hpp"

#include "core/format.hpp"

namespace laylearn {

int setting_count(const ConfigNode& node, const char* key, int fallback, int min_value) {
  auto n = node.get(key);
  if (!n) return fallback;
  const std::int64_t v = n->as_int();
  if (v < min_value || v > 1000000) {
    n->fail("a whole number from " + std::to_string(min_value) + " to 1000000");
  }
  return static_cast<int>(v);
}

double setting_number(const ConfigNode& node, const char* key, double fallback, double lo,
                      double hi, bool lo_open) {
  auto n = node.get(key);
  if (!n) return fallback;
  const double v = n->as_double();
  if ((lo_open ? v <= lo : v < lo) || v > hi) {
    n->fail("a number in " + std::string(lo_open ? "(" : "[") + fmt_num(lo) + ", " + fmt_num(hi) +
            "]");
  }
  return v;
}

std::string setting_choice(const ConfigNode& node, const char* key, const std::string& fallback,
                           const std::vector<std::string>& choices) {
  auto n = node.get(key);
  if (!n) return fallback;
  const std::string v = n->as_string();
  for (const auto& c : choices) {
    if (c == v) return v;
  }
  n->fail("one of {" + join(choices, ", ") + "}");
}

}  // namespace laylearn
