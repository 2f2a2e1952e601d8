// What a run saves after every iteration so that --resume continues exactly
// (docs/run-directory.md).
#pragma once

#include <nlohmann/json.hpp>

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>

namespace laylearn {

// A prefix of a log the checkpoint vouches for: its length and the SHA-256 of those bytes.
struct LogPrefix {
  std::uint64_t bytes = 0;
  std::string sha256;  // of the first `bytes` bytes; empty in a checkpoint of format 1
};

struct Checkpoint {
  std::string layer;
  std::string learner;
  std::int64_t iterations = 0;           // finished iterations
  std::int64_t trials = 0;               // trials of those iterations
  double robot_seconds = 0;              // their robot time, summed in log order
  std::optional<double> best_score;      // the best policy score so far (progress display)
  LogPrefix iterations_log;              // iterations.jsonl at this point
  LogPrefix trials_log;                  // trials.jsonl at this point
  std::optional<LogPrefix> timings_log;  // timings.jsonl at this point (none in format 1)
  nlohmann::json learner_state;
  // The SHA-256 of result.yaml, recorded just before it is written (none until then).
  std::optional<std::string> result_sha256;
  // Read from a checkpoint of format 1 (written before checkpoints carried digests): neither it
  // nor the logs can be verified byte for byte, only cross-checked.
  bool unverified = false;
  // As read: the digest the file carries and the one of its content (empty when unverified).
  std::string recorded_sha256, content_sha256;

  // The content the digest covers (every key but `sha256`).
  nlohmann::json to_json() const;
};

// Writes atomically, with the SHA-256 of to_json().dump() as `sha256`.
void write_checkpoint(const std::filesystem::path& file, const Checkpoint& c);
// A missing, unreadable or malformed checkpoint is an InputError naming the file and key.
Checkpoint read_checkpoint(const std::filesystem::path& file);
// An InputError unless the content read has the digest the file carries (a checkpoint changed
// after it was written). Kept apart so a resume can first name a specific mismatch.
void check_checkpoint_digest(const std::filesystem::path& file, const Checkpoint& c);

}  // namespace laylearn
