// What a set of timed gait traversals came to: each traversal's speed and the falls. One summary
// for every command that measures a gait (gait traverse, reproduce), as AcquisitionSummary is
// for ball acquisition. Robot time is summed by the callers, each in the order its output has
// always used.
#pragma once

#include <span>
#include <vector>

#include "core/task.hpp"

namespace laylearn {

struct TraversalSummary {
  std::vector<double> speeds_mm_s;  // one per traversal, in trial order
  long falls = 0;

  void add(const TrialOutcome& t);
  static TraversalSummary of(std::span<const TrialOutcome> trials);

  // The mean speed (mm/s), summed in trial order; NaN for no traversals.
  double mean_speed_mm_s() const;
};

}  // namespace laylearn
