#include "tasks/traversal_summary.hpp"

#include <limits>

namespace laylearn {

void TraversalSummary::add(const TrialOutcome& t) {
  speeds_mm_s.push_back(t.value);
  falls += t.detail.value("fell", false) ? 1 : 0;
}

TraversalSummary TraversalSummary::of(std::span<const TrialOutcome> trials) {
  TraversalSummary s;
  for (const TrialOutcome& t : trials) s.add(t);
  return s;
}

double TraversalSummary::mean_speed_mm_s() const {
  if (speeds_mm_s.empty()) return std::numeric_limits<double>::quiet_NaN();
  double sum = 0;
  for (const double v : speeds_mm_s) sum += v;
  return sum / static_cast<double>(speeds_mm_s.size());
}

}  // namespace laylearn
