// What a run saves after every iteration so that --resume continues exactly
// (docs/run-directory.md).
#pragma once

#include <nlohmann/json.hpp>

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>

namespace laylearn {

struct Checkpoint {
  std::string layer;
  std::string learner;
  std::int64_t iterations = 0;         // finished iterations
  std::int64_t trials = 0;             // trials of those iterations
  double robot_seconds = 0;            // their robot time, summed in log order
  std::optional<double> best_score;    // the best policy score so far (progress display)
  std::uint64_t iterations_bytes = 0;  // length of iterations.jsonl at this point
  std::uint64_t trials_bytes = 0;      // length of trials.jsonl at this point
  nlohmann::json learner_state;

  nlohmann::json to_json() const;
};

// Writes atomically.
void write_checkpoint(const std::filesystem::path& file, const Checkpoint& c);
// A missing, unreadable or malformed checkpoint is an InputError naming the file and key.
Checkpoint read_checkpoint(const std::filesystem::path& file);

}  // namespace laylearn
