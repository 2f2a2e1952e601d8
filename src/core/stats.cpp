#include "core/stats.hpp"

#include <algorithm>
#include <boost/math/distributions/students_t.hpp>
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

double student_t_quantile(double p, double df) {
  if (!(p > 0 && p < 1 && df > 0 && std::isfinite(df)))
    throw std::invalid_argument("student_t_quantile: need 0 < p < 1 and finite df > 0");
  return boost::math::quantile(boost::math::students_t_distribution<double>(df), p);
}

double mean_of(std::span<const double> v) {
  if (v.empty()) throw std::invalid_argument("mean of no values");
  double sum = 0;
  for (double x : v) sum += x;
  return sum / static_cast<double>(v.size());
}

MeanT95 mean_t95(std::span<const double> v) {
  MeanT95 out{mean_of(v), std::nullopt};
  if (v.size() < 2) return out;
  double ss = 0;
  for (double x : v) ss += (x - out.mean) * (x - out.mean);
  const double n = static_cast<double>(v.size());
  const double half = student_t_quantile(0.975, n - 1) * std::sqrt(ss / (n - 1) / n);
  out.ci95 = std::pair{out.mean - half, out.mean + half};
  return out;
}

Interval wilson95(long k, long n) {
  if (n <= 0 || k < 0 || k > n) throw std::invalid_argument("wilson95: need 0 <= k <= n, n > 0");
  const auto [lo, hi] = wilson_interval(k, n, kZ95);
  return {lo, hi, "wilson"};
}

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
