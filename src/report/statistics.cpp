#include "report/statistics.hpp"

#include <stdexcept>

namespace laylearn {

Interval wilson95(long k, long n) {
  if (n <= 0 || k < 0 || k > n) throw std::invalid_argument("wilson95: need 0 <= k <= n, n > 0");
  const auto [lo, hi] = wilson_interval(k, n, kZ95);
  return {lo, hi, "wilson"};
}

double mean(std::span<const double> v) { return mean_of(v); }

std::optional<Interval> t_interval95(std::span<const double> v) {
  if (v.size() < 2) return std::nullopt;
  const auto [lo, hi] = *mean_t95(v).ci95;
  return Interval{lo, hi, "t"};
}

bool all_binary(std::span<const double> v) {
  for (double x : v) {
    if (x != 0.0 && x != 1.0) return false;
  }
  return true;
}

std::optional<Interval> interval95(std::span<const double> v, bool binary) {
  if (v.empty()) return std::nullopt;
  if (binary) {
    long k = 0;
    for (double x : v) k += x == 1.0 ? 1 : 0;
    return wilson95(k, static_cast<long>(v.size()));
  }
  return t_interval95(v);
}

}  // namespace laylearn
