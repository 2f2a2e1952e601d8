#include "runs/progress_estimate.hpp"

#include <algorithm>
#include <cmath>

#include "core/duration.hpp"

namespace laylearn {

std::optional<std::int64_t> planned_learning_trials(const ProgressCounts& c) {
  std::optional<std::int64_t> plan;
  if (c.iterations_budget && c.iterations > 0) {
    const std::int64_t left = std::max<std::int64_t>(*c.iterations_budget - c.iterations, 0);
    // Rounded to the nearest trial: learners with batches of varying size (Nelder-Mead) give
    // a mean that is not whole.
    const double per_iteration =
        static_cast<double>(c.trials) / static_cast<double>(c.iterations);
    plan = c.trials + static_cast<std::int64_t>(std::llround(per_iteration * left));
  } else if (c.iterations_budget && *c.iterations_budget == 0) {
    plan = 0;
  }
  if (c.trials_budget) plan = plan ? std::min(*plan, *c.trials_budget) : *c.trials_budget;
  return plan;
}

std::optional<double> eta_seconds(const ProgressCounts& c) {
  const std::optional<std::int64_t> plan = planned_learning_trials(c);
  if (!plan || c.session_trials <= 0) return std::nullopt;
  const std::int64_t left = std::max<std::int64_t>(*plan - c.trials, 0) + c.final_trials;
  return static_cast<double>(left) * c.session_wall_seconds /
         static_cast<double>(c.session_trials);
}

std::string eta_text(const std::optional<double>& seconds) {
  return seconds ? "ETA " + duration_text(*seconds) : std::string("ETA -");
}

}  // namespace laylearn
