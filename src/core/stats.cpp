#include "core/stats.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace laylearn {

std::pair<double, double> wilson_interval(long successes, long n, double z) {
  if (n < 0 || successes < 0 || successes > n || !(z > 0)) {
    throw std::invalid_argument("wilson_interval: need 0 <= successes <= n and z > 0");
  }
  if (n == 0) return {0.0, 1.0};
  const double nn = static_cast<double>(n);
  const double p = static_cast<double>(successes) / nn;
  const double z2 = z * z;
  const double centre = (p + z2 / (2 * nn)) / (1 + z2 / nn);
  const double half = z / (1 + z2 / nn) * std::sqrt(p * (1 - p) / nn + z2 / (4 * nn * nn));
  return {std::max(0.0, centre - half), std::min(1.0, centre + half)};
}

}  // namespace laylearn
