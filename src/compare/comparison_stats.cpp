#include "compare/comparison_stats.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "core/stats.hpp"

namespace laylearn {
namespace {

double x_of(const CurveSample& p, CurveAxis axis) {
  return axis == CurveAxis::trials ? static_cast<double>(p.trials) : p.robot_seconds;
}

}  // namespace

double student_t_975(int df) {
  if (df < 1) throw std::invalid_argument("student_t_975: df must be >= 1");
  return student_t_quantile(0.975, df);
}

MeanInterval mean_ci95(std::span<const double> values) {
  if (values.empty()) throw std::invalid_argument("mean_ci95: no values");
  const MeanT95 m = mean_t95(values);  // core/stats.hpp: the one t interval
  MeanInterval out{m.mean, std::nullopt};
  if (m.ci95) out.ci95 = Bounds95{m.ci95->first, m.ci95->second};
  return out;
}

std::vector<MeanCurvePoint> mean_step_curve(std::span<const std::vector<CurveSample>> runs,
                                            CurveAxis axis) {
  if (runs.empty()) throw std::invalid_argument("mean_step_curve: no runs");
  std::vector<double> xs;
  for (const auto& run : runs) {
    if (run.empty() || x_of(run.front(), axis) != 0) {
      throw std::invalid_argument("mean_step_curve: every run must start at 0");
    }
    for (const CurveSample& p : run) xs.push_back(x_of(p, axis));
  }
  std::sort(xs.begin(), xs.end());
  xs.erase(std::unique(xs.begin(), xs.end()), xs.end());
  std::vector<std::size_t> at(runs.size(), 0);  // each run's current point
  std::vector<MeanCurvePoint> out;
  std::vector<double> scores(runs.size());
  for (double x : xs) {
    for (std::size_t r = 0; r < runs.size(); ++r) {
      while (at[r] + 1 < runs[r].size() && x_of(runs[r][at[r] + 1], axis) <= x) ++at[r];
      scores[r] = runs[r][at[r]].score;
    }
    const MeanInterval m = mean_ci95(scores);
    out.push_back({x, m.mean, m.ci95});
  }
  return out;
}

std::optional<double> first_reach(std::span<const MeanCurvePoint> curve, double level) {
  for (const MeanCurvePoint& p : curve) {
    if (p.mean >= level) return p.x;
  }
  return std::nullopt;
}

std::optional<CurveSample> first_reach(std::span<const CurveSample> curve, double level) {
  for (const CurveSample& p : curve) {
    if (p.score >= level) return p;
  }
  return std::nullopt;
}

}  // namespace laylearn
