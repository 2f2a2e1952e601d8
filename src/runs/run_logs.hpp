// What the logs of a run directory say a checkpoint must hold (docs/run-directory.md): read from
// the prefixes a checkpoint vouches for, so --resume can cross-check every number it restores.
#pragma once

#include <nlohmann/json.hpp>

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

namespace laylearn {

// The iterations of iterations.jsonl's first bytes, summed as the run sums them.
struct IterationLogTotals {
  std::int64_t iterations = 0;
  std::int64_t trials = 0;           // trials of every policy of every iteration
  double robot_seconds = 0;          // per policy in trial order, then policies in log order
  std::optional<double> best_score;  // the highest policy score (none if every score is NaN)
  nlohmann::json last_next_base;     // null before the first iteration
};

// Every line must be a whole JSON object of iteration 0, 1, ... in order, with its policies'
// scores and trials; InputError naming `file`, the line and what is wrong otherwise.
IterationLogTotals read_iteration_log(std::string_view text, const std::string& file);

// The trial lines of trials.jsonl's first bytes: whole lines, each a JSON object of one of the
// first `iterations` iterations. Returns how many there are; InputError otherwise.
std::int64_t count_trial_lines(std::string_view text, std::int64_t iterations,
                               const std::string& file);

}  // namespace laylearn
