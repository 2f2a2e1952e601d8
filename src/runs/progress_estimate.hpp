// Where a learning run is and how long is left (issue 24, item 4): the planned number of trials
// from the budget, and an ETA from the wall time per trial this run has measured so far. Pure
// arithmetic, so the progress line and the live page say the same and tests can check it.
#pragma once

#include <cstdint>
#include <optional>
#include <string>

namespace laylearn {

struct ProgressCounts {
  std::int64_t iterations = 0;                    // finished, resumed ones included
  std::optional<std::int64_t> iterations_budget;  // budget.iterations
  std::int64_t trials = 0;                        // learning trials finished, resumed included
  std::optional<std::int64_t> trials_budget;      // budget.trials
  std::int64_t final_trials = 0;                  // of the final evaluation, still to come
  // Measured in this process only (a resumed run's earlier wall time is not known to it).
  std::int64_t session_trials = 0;
  double session_wall_seconds = 0;
};

// The learning trials the run will have made when it stops, final ones not included: the trial
// budget (an iteration never passes it, so this is an upper bound), or with an iteration budget
// the iterations to go times the mean trials per iteration so far, whichever is smaller. None
// when neither budget is known or no iteration has finished under an iteration budget.
std::optional<std::int64_t> planned_learning_trials(const ProgressCounts& c);

// Seconds left: the trials to go (learning ones to the plan, then the final ones) times the
// measured wall seconds per trial. None without a plan or before this process ran a trial.
std::optional<double> eta_seconds(const ProgressCounts& c);

// "ETA 3 min 05 s", or "ETA -" when unknown.
std::string eta_text(const std::optional<double>& seconds);

}  // namespace laylearn
