// The statistics every room shares: Wilson's interval for success rates and Student's t
// quantiles for intervals of means (from Boost.Math, not written by hand).
#pragma once

#include <utility>

namespace laylearn {

// Wilson's score interval for a binomial proportion (Wilson 1927): successes out of n trials at
// the normal quantile z (1.96: 95%). Unlike the normal approximation it stays inside [0, 1] and
// is sensible at 0 and n successes. n = 0 gives [0, 1]. Throws std::invalid_argument unless
// 0 <= successes <= n and z > 0.
std::pair<double, double> wilson_interval(long successes, long n, double z = 1.96);

// The p-quantile (0 < p < 1) of Student's t distribution with df > 0 degrees of freedom
// (boost::math::students_t). Throws std::invalid_argument otherwise.
double student_t_quantile(double p, double df);

}  // namespace laylearn
