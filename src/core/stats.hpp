// The statistics every room shares: Wilson's interval for success rates and Student's t
// intervals of means (the t quantiles from Boost.Math, not written by hand). One z, one t rule.
#pragma once

#include <optional>
#include <span>
#include <string>
#include <utility>

namespace laylearn {

// The standard normal's 97.5% quantile: the z of every 95% interval in the project.
inline constexpr double kZ95 = 1.959963984540054;

// Wilson's score interval for a binomial proportion (Wilson 1927): successes out of n trials at
// the normal quantile z (kZ95: 95%). Unlike the normal approximation it stays inside [0, 1] and
// is sensible at 0 and n successes. n = 0 gives [0, 1]. Throws std::invalid_argument unless
// 0 <= successes <= n and z > 0.
std::pair<double, double> wilson_interval(long successes, long n, double z = kZ95);

// The p-quantile (0 < p < 1) of Student's t distribution with df > 0 degrees of freedom
// (boost::math::students_t). Throws std::invalid_argument otherwise.
double student_t_quantile(double p, double df);

// The mean of the values (summed in order); std::invalid_argument for none.
double mean_of(std::span<const double> values);
// The mean and its two-sided 95% Student's t interval, mean +- t(0.975, n-1) s / sqrt(n): the
// one t interval of the project (reports, comparisons, the reproduction's tables). No interval
// for fewer than two values; std::invalid_argument for none.
struct MeanT95 {
  double mean = 0;
  std::optional<std::pair<double, double>> ci95;
};
MeanT95 mean_t95(std::span<const double> values);

// An interval with the rule that made it, for the report and a task's summary.
struct Interval {
  double lo = 0, hi = 0;
  std::string method;  // "wilson" or "t"
};

// Wilson score interval for k successes in n > 0 trials at z = kZ95; std::invalid_argument
// otherwise.
Interval wilson95(long k, long n);
// mean_t95's interval; none for fewer than two values.
std::optional<Interval> t_interval95(std::span<const double> values);
bool all_binary(std::span<const double> values);  // every value exactly 0 or 1
// The interval for the mean of `values`: Wilson when `binary` (success / failure trials), t
// otherwise (none for fewer than two values); none for no values.
std::optional<Interval> interval95(std::span<const double> values, bool binary);

}  // namespace laylearn
