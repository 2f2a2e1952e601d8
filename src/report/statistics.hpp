// 95% intervals for the report (docs/report.md): Wilson's score interval for success rates (the
// paper's capture trials are 0/1), Student's t interval for trial values otherwise.
#pragma once

#include <optional>
#include <span>
#include <string>

#include "core/stats.hpp"  // student_t_quantile

namespace laylearn {

struct Interval {
  double lo = 0, hi = 0;
  std::string method;  // "wilson" or "t"
};

// Wilson score interval for k successes in n > 0 trials at z = 1.959964 (95%).
Interval wilson95(long k, long n);
// mean +- t(0.975, n-1) s / sqrt(n); none for fewer than two values.
std::optional<Interval> t_interval95(std::span<const double> values);
bool all_binary(std::span<const double> values);  // every value exactly 0 or 1
double mean(std::span<const double> values);
// The interval for the mean of `values`: Wilson when `binary`, t otherwise (none if n < 2).
std::optional<Interval> interval95(std::span<const double> values, bool binary);

}  // namespace laylearn
