#include "report/statistics.hpp"

#include <cmath>
#include <numeric>
#include <stdexcept>

namespace laylearn {
namespace {

constexpr double kZ95 = 1.959963984540054;

}  // namespace

Interval wilson95(long k, long n) {
  if (n <= 0 || k < 0 || k > n) throw std::invalid_argument("wilson95: need 0 <= k <= n, n > 0");
  const auto [lo, hi] = wilson_interval(k, n, kZ95);
  return {lo, hi, "wilson"};
}

double mean(std::span<const double> v) {
  if (v.empty()) throw std::invalid_argument("mean of no values");
  return std::accumulate(v.begin(), v.end(), 0.0) / static_cast<double>(v.size());
}

std::optional<Interval> t_interval95(std::span<const double> v) {
  if (v.size() < 2) return std::nullopt;
  const double m = mean(v);
  double ss = 0;
  for (double x : v) ss += (x - m) * (x - m);
  const double n = static_cast<double>(v.size());
  const double half = student_t_quantile(0.975, n - 1) * std::sqrt(ss / (n - 1) / n);
  return Interval{m - half, m + half, "t"};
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
