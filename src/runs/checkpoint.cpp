#include "runs/checkpoint.hpp"

#include <fstream>
#include <sstream>

#include "core/atomic_file.hpp"
#include "core/errors.hpp"
#include "core/excerpt.hpp"
#include "core/sha256.hpp"

namespace laylearn {
namespace {

constexpr const char* kFormat = "laylearn checkpoint 2";
constexpr const char* kFormatWithoutDigests = "laylearn checkpoint 1";

const nlohmann::json& field(const nlohmann::json& j, const std::string& file, const char* key,
                            const char* expected, bool (nlohmann::json::*is)() const noexcept) {
  if (!j.contains(key)) throw InputError(file, key, expected, "nothing (the key is missing)");
  const nlohmann::json& v = j.at(key);
  if (!(v.*is)()) throw InputError(file, key, expected, v.dump());
  return v;
}

bool is_sha256(const std::string& s) {
  if (s.size() != 64) return false;
  for (char c : s) {
    if (!((c >= '0' && c <= '9') || (c >= 'a' && c <= 'f'))) return false;
  }
  return true;
}

std::string digest_field(const nlohmann::json& j, const std::string& file, const char* key) {
  const std::string s = field(j, file, key, "a SHA-256 (64 hex digits)", &nlohmann::json::is_string)
                            .get<std::string>();
  if (!is_sha256(s)) throw InputError(file, key, "a SHA-256 (64 hex digits)", quote_input(s));
  return s;
}

std::uint64_t bytes_field(const nlohmann::json& j, const std::string& file, const char* key) {
  return field(j, file, key, "a whole number >= 0", &nlohmann::json::is_number_unsigned)
      .get<std::uint64_t>();
}

}  // namespace

nlohmann::json Checkpoint::to_json() const {
  nlohmann::json j = {{"format", kFormat},
                      {"layer", layer},
                      {"learner", learner},
                      {"iterations", iterations},
                      {"trials", trials},
                      {"robot_seconds", robot_seconds},
                      {"iterations_bytes", iterations_log.bytes},
                      {"iterations_sha256", iterations_log.sha256},
                      {"trials_bytes", trials_log.bytes},
                      {"trials_sha256", trials_log.sha256},
                      {"learner_state", learner_state}};
  const LogPrefix timings = timings_log.value_or(LogPrefix{0, sha256_hex("")});
  j["timings_bytes"] = timings.bytes;
  j["timings_sha256"] = timings.sha256;
  j["best_score"] = best_score ? nlohmann::json(*best_score) : nlohmann::json(nullptr);
  j["result_sha256"] = result_sha256 ? nlohmann::json(*result_sha256) : nlohmann::json(nullptr);
  return j;
}

void write_checkpoint(const std::filesystem::path& file, const Checkpoint& c) {
  nlohmann::json j = c.to_json();
  // Keys are sorted, numbers written in their shortest exact form: the dump of the parsed file
  // is this dump again, so a reader can recompute the digest.
  j["sha256"] = sha256_hex(j.dump());
  write_file_atomically(file, j.dump(1) + "\n");
}

Checkpoint read_checkpoint(const std::filesystem::path& path) {
  const std::string file = path.string();
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(file, "", "a checkpoint file", "no such file or no permission");
  std::ostringstream text;
  text << in.rdbuf();
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(text.str());
  } catch (const nlohmann::json::parse_error& e) {
    throw InputError(file, "", "a checkpoint (JSON)", "a corrupt file: " + json_error_text(e.what()));
  }
  if (!j.is_object()) throw InputError(file, "", "a checkpoint (a JSON object)", j.type_name());
  const auto& format =
      field(j, file, "format", "the string 'laylearn checkpoint 2'", &nlohmann::json::is_string);
  Checkpoint c;
  c.unverified = format == kFormatWithoutDigests;
  if (format != kFormat && !c.unverified)
    throw InputError(file, "format", std::string("'") + kFormat + "'", format.dump());
  c.layer = field(j, file, "layer", "a string", &nlohmann::json::is_string).get<std::string>();
  c.learner = field(j, file, "learner", "a string", &nlohmann::json::is_string).get<std::string>();
  c.iterations =
      field(j, file, "iterations", "a whole number >= 0", &nlohmann::json::is_number_unsigned)
          .get<std::int64_t>();
  c.trials = field(j, file, "trials", "a whole number >= 0", &nlohmann::json::is_number_unsigned)
                 .get<std::int64_t>();
  if (c.iterations < 0) throw InputError(file, "iterations", "a whole number >= 0", "more");
  if (c.trials < 0) throw InputError(file, "trials", "a whole number >= 0", "more");
  c.robot_seconds =
      field(j, file, "robot_seconds", "a number", &nlohmann::json::is_number).get<double>();
  c.iterations_log.bytes = bytes_field(j, file, "iterations_bytes");
  c.trials_log.bytes = bytes_field(j, file, "trials_bytes");
  if (!c.unverified) {
    c.iterations_log.sha256 = digest_field(j, file, "iterations_sha256");
    c.trials_log.sha256 = digest_field(j, file, "trials_sha256");
    c.timings_log =
        LogPrefix{bytes_field(j, file, "timings_bytes"), digest_field(j, file, "timings_sha256")};
  }
  if (!j.contains("best_score"))
    throw InputError(file, "best_score", "a number or null", "nothing");
  const auto& best = j.at("best_score");
  if (best.is_number()) {
    c.best_score = best.get<double>();
  } else if (!best.is_null()) {
    throw InputError(file, "best_score", "a number or null", best.dump());
  }
  c.learner_state = field(j, file, "learner_state", "an object", &nlohmann::json::is_object);
  if (!c.unverified) {
    if (!j.contains("result_sha256"))
      throw InputError(file, "result_sha256", "a SHA-256 or null", "nothing");
    if (!j.at("result_sha256").is_null()) c.result_sha256 = digest_field(j, file, "result_sha256");
    c.recorded_sha256 = digest_field(j, file, "sha256");
    j.erase("sha256");
    c.content_sha256 = sha256_hex(j.dump());
  }
  return c;
}

void check_checkpoint_digest(const std::filesystem::path& file, const Checkpoint& c) {
  if (c.content_sha256 == c.recorded_sha256) return;
  throw InputError(file.string(), "sha256",
                   "the SHA-256 of the checkpoint's other keys (" + c.recorded_sha256 + ")",
                   c.content_sha256 + ": the file was changed after it was written");
}

}  // namespace laylearn
