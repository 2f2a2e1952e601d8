// 95% intervals for the report (docs/report.md): Wilson's score interval for success rates (the
// paper's capture trials are 0/1), Student's t interval for trial values otherwise.
#pragma once

#include <optional>
#include <span>
#include <string>

#include "core/stats.hpp"  // the one z and t rule

namespace laylearn {

struct Interval {
  double lo = 0, hi = 0;
  std::string method;  // "wilson" or "t"
};

// Wilson score interval for k successes in n > 0 trials at z = kZ95 (core/stats.hpp).
Interval wilson95(long k, long n);
// core/stats.hpp's mean_t95 interval; none for fewer than two values.
std::optional<Interval> t_interval95(std::span<const double> values);
bool all_binary(std::span<const double> values);  // every value exactly 0 or 1
double mean(std::span<const double> values);
// The interval for the mean of `values`: Wilson when `binary`, t otherwise (none if n < 2).
std::optional<Interval> interval95(std::span<const double> values, bool binary);

}  // namespace laylearn
