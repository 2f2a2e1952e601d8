#include "cli/trials_out.hpp"

#include <nlohmann/json.hpp>

#include <filesystem>

#include "core/errors.hpp"
#include "core/excerpt.hpp"
#include "core/task.hpp"

namespace laylearn::cli {

void check_trials_out(const std::optional<std::string>& path) {
  if (!path) return;
  const std::filesystem::path folder = std::filesystem::absolute(*path).parent_path();
  if (!std::filesystem::is_directory(folder)) {
    throw InputError("", "--trials-out", "a file in an existing folder",
                     quote_input(*path, 300) + ", whose folder does not exist");
  }
}

std::string trial_lines(const std::vector<EvalResult>& results, TrialValue value) {
  std::string lines;
  for (std::size_t e = 0; e < results.size(); ++e) {
    for (std::size_t k = 0; k < results[e].trials.size(); ++k) {
      const TrialOutcome& t = results[e].trials[k];
      nlohmann::ordered_json line;
      line["evaluation"] = e;
      line["trial"] = k;
      if (value == TrialValue::success) {
        line["success"] = trial_succeeded(t);
      } else {
        line["value"] = t.value;
      }
      line["robot_seconds"] = t.robot_seconds;
      for (auto it = t.detail.begin(); it != t.detail.end(); ++it) line[it.key()] = it.value();
      lines += line.dump() + "\n";
    }
  }
  return lines;
}

}  // namespace laylearn::cli
