#include "core/duration.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace laylearn {

std::string duration_text(double seconds) {
  const auto s = static_cast<long long>(std::llround(std::max(seconds, 0.0)));
  char text[64];
  if (s < 60) {
    std::snprintf(text, sizeof text, "%lld s", s);
  } else if (s < 3600) {
    std::snprintf(text, sizeof text, "%lld min %02lld s", s / 60, s % 60);
  } else {
    // Minutes rounded, not cut: 2 h 59 min 40 s is "3 h 00 min".
    const long long m = (s + 30) / 60;
    std::snprintf(text, sizeof text, "%lld h %02lld min", m / 60, m % 60);
  }
  return text;
}

}  // namespace laylearn
