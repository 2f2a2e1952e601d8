// The statistics of a comparison (docs/comparison.md): intervals over seeds, learning curves as
// step functions, their mean over seeds, and the first point where a curve reaches a level.
#pragma once

#include <cstdint>
#include <optional>
#include <span>
#include <vector>

namespace laylearn {

// An interval's bounds alone (core/stats.hpp's Interval also names its method), as the
// comparison's files give them.
struct Bounds95 {
  double lo = 0, hi = 0;
  bool operator==(const Bounds95&) const = default;
};

// The 97.5% quantile of Student's t with `df` >= 1 degrees of freedom (exact for integer df).
double student_t_975(int df);

// Mean and two-sided 95% t-interval of the mean; no interval for fewer than two values.
struct MeanInterval {
  double mean = 0;
  std::optional<Bounds95> ci95;
};
MeanInterval mean_ci95(std::span<const double> values);

// One point of a run's curve: the recommendation after `iteration` iterations (0: the policy
// before any), the learning trials and robot time spent until then, and its measured score.
struct CurveSample {
  std::int64_t iteration = 0;
  std::int64_t trials = 0;
  double robot_seconds = 0;
  double score = 0;
};

// A point of the mean curve over seeds: at x (trials or robot seconds) each run's score is that
// of its last point at or before x (the recommendation holds until the next one is made).
struct MeanCurvePoint {
  double x = 0;
  double mean = 0;
  std::optional<Bounds95> ci95;
};
enum class CurveAxis { trials, robot_seconds };
// Every run must start at x = 0. Points at each x where some run changes, in increasing order.
std::vector<MeanCurvePoint> mean_step_curve(std::span<const std::vector<CurveSample>> runs,
                                            CurveAxis axis);

// The first x at which the curve is at or above `level`; none if it never is.
std::optional<double> first_reach(std::span<const MeanCurvePoint> curve, double level);
// The first point of a run's curve at or above `level`.
std::optional<CurveSample> first_reach(std::span<const CurveSample> curve, double level);

}  // namespace laylearn
