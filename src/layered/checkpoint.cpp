#include "layered/checkpoint.hpp"

#include <fstream>
#include <sstream>

#include "core/atomic_file.hpp"
#include "core/errors.hpp"

namespace laylearn {
namespace {

constexpr const char* kFormat = "laylearn checkpoint 1";

const nlohmann::json& field(const nlohmann::json& j, const std::string& file, const char* key,
                            const char* expected, bool (nlohmann::json::*is)() const noexcept) {
  if (!j.contains(key)) throw InputError(file, key, expected, "nothing (the key is missing)");
  const nlohmann::json& v = j.at(key);
  if (!(v.*is)()) throw InputError(file, key, expected, v.dump());
  return v;
}

}  // namespace

nlohmann::json Checkpoint::to_json() const {
  nlohmann::json j = {{"format", kFormat},
                      {"layer", layer},
                      {"learner", learner},
                      {"iterations", iterations},
                      {"trials", trials},
                      {"robot_seconds", robot_seconds},
                      {"iterations_bytes", iterations_bytes},
                      {"trials_bytes", trials_bytes},
                      {"learner_state", learner_state}};
  j["best_score"] = best_score ? nlohmann::json(*best_score) : nlohmann::json(nullptr);
  return j;
}

void write_checkpoint(const std::filesystem::path& file, const Checkpoint& c) {
  write_file_atomically(file, c.to_json().dump(1) + "\n");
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
    throw InputError(file, "", "a checkpoint (JSON)", std::string("a corrupt file: ") + e.what());
  }
  if (!j.is_object()) throw InputError(file, "", "a checkpoint (a JSON object)", j.type_name());
  const auto& format =
      field(j, file, "format", "the string 'laylearn checkpoint 1'", &nlohmann::json::is_string);
  if (format != kFormat)
    throw InputError(file, "format", std::string("'") + kFormat + "'", format.dump());
  Checkpoint c;
  c.layer = field(j, file, "layer", "a string", &nlohmann::json::is_string).get<std::string>();
  c.learner = field(j, file, "learner", "a string", &nlohmann::json::is_string).get<std::string>();
  c.iterations =
      field(j, file, "iterations", "a whole number >= 0", &nlohmann::json::is_number_unsigned)
          .get<std::int64_t>();
  c.trials = field(j, file, "trials", "a whole number >= 0", &nlohmann::json::is_number_unsigned)
                 .get<std::int64_t>();
  c.robot_seconds =
      field(j, file, "robot_seconds", "a number", &nlohmann::json::is_number).get<double>();
  c.iterations_bytes =
      field(j, file, "iterations_bytes", "a whole number >= 0", &nlohmann::json::is_number_unsigned)
          .get<std::uint64_t>();
  c.trials_bytes =
      field(j, file, "trials_bytes", "a whole number >= 0", &nlohmann::json::is_number_unsigned)
          .get<std::uint64_t>();
  if (!j.contains("best_score"))
    throw InputError(file, "best_score", "a number or null", "nothing");
  const auto& best = j.at("best_score");
  if (best.is_number()) {
    c.best_score = best.get<double>();
  } else if (!best.is_null()) {
    throw InputError(file, "best_score", "a number or null", best.dump());
  }
  c.learner_state = field(j, file, "learner_state", "an object", &nlohmann::json::is_object);
  return c;
}

}  // namespace laylearn
