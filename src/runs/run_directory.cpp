#include "runs/run_directory.hpp"

#include <nlohmann/json.hpp>

#include <fstream>
#include <stdexcept>
#include <string>

#include "core/atomic_file.hpp"
#include "core/config_node.hpp"
#include "core/errors.hpp"
#include "core/excerpt.hpp"
#include "core/format.hpp"
#include "core/jsonl_log.hpp"
#include "core/output_directory.hpp"
#include "core/sha256.hpp"
#include "runs/learn_config.hpp"
#include "runs/run_logs.hpp"

namespace laylearn {
namespace fs = std::filesystem;
namespace {

std::uint64_t file_size_or_zero(const fs::path& p) {
  std::error_code ec;
  const auto n = fs::file_size(p, ec);
  return ec ? 0 : static_cast<std::uint64_t>(n);
}

std::string read_prefix(const fs::path& p, std::uint64_t bytes) {
  std::ifstream in(p, std::ios::binary);
  std::string s(bytes, '\0');
  if (bytes > 0 && !in.read(s.data(), static_cast<std::streamsize>(bytes))) {
    throw InputError(p.string(), "", "a readable log", "a read error");
  }
  return s;
}

std::string optional_text(const std::optional<double>& v) {
  return v ? fmt_num(*v) : std::string("none");
}

// The numbers the checkpoint restores must be the ones its iteration log adds up to.
void cross_check(const RunDirectory& dir, const Checkpoint& c, const IterationLogTotals& t) {
  const std::string file = dir.checkpoint().string();
  const std::string from_log = " (from the " + std::to_string(t.iterations) +
                               " iterations of iterations.jsonl it vouches for)";
  if (t.iterations != c.iterations) {
    throw InputError(
        file, "iterations_bytes",
        "the length of " + std::to_string(c.iterations) + " whole lines of iterations.jsonl",
        std::to_string(c.iterations_log.bytes) + " bytes holding " + std::to_string(t.iterations) +
            " lines");
  }
  if (t.trials != c.trials) {
    throw InputError(file, "trials", std::to_string(t.trials) + from_log, std::to_string(c.trials));
  }
  if (t.robot_seconds != c.robot_seconds) {
    throw InputError(file, "robot_seconds", fmt_num(t.robot_seconds) + from_log,
                     fmt_num(c.robot_seconds));
  }
  if (t.best_score != c.best_score) {
    throw InputError(file, "best_score", optional_text(t.best_score) + from_log,
                     optional_text(c.best_score));
  }
}

// The state restored must recommend what the last iteration logged as its next base; with no
// iteration yet it must be the state a fresh run starts from, bit for bit.
void check_learner_state(const RunDirectory& dir, const Checkpoint& c, const ParameterSpace& space,
                         const IterationLogTotals& t, const Learner& learner) {
  const std::string file = dir.checkpoint().string();
  if (c.iterations == 0) return;
  const nlohmann::json recommended = space.to_json(learner.recommend());
  if (recommended != t.last_next_base) {
    throw InputError(file, "learner_state",
                     "a state recommending the last next_base of iterations.jsonl, " +
                         t.last_next_base.dump().substr(0, 160),
                     "one recommending " + recommended.dump().substr(0, 160));
  }
}

void check_prefix_digest(const fs::path& log, const std::string& text, const LogPrefix& p) {
  const std::string actual = sha256_hex(text);
  if (actual != p.sha256) {
    throw InputError(log.string(), "",
                     "its first " + std::to_string(p.bytes) +
                         " bytes to have the SHA-256 the checkpoint records (" + p.sha256 + ")",
                     actual + ": the log was changed after the checkpoint was written");
  }
}

}  // namespace

void check_new_run_directory(const RunDirectory& dir) {
  check_new_output_directory(dir.root, "run", {dir.config(), dir.checkpoint(), dir.iterations()});
}

namespace {
const char* const kUnstartedFiles[] = {"config.yaml", "config.yaml.tmp", "checkpoint.json.tmp"};
}  // namespace

bool holds_only_unstarted_run(const RunDirectory& dir) {
  std::error_code ec;
  if (!fs::is_directory(dir.root, ec)) return false;
  bool config = false;
  for (const fs::directory_entry& e : fs::directory_iterator(dir.root, ec)) {
    const std::string name = e.path().filename().string();
    bool known = false;
    for (const char* f : kUnstartedFiles) known = known || name == f;
    // Only regular files, not links: nothing outside the folder is ever removed.
    if (!known || !e.is_regular_file(ec) || e.is_symlink(ec)) return false;
    config = config || name != "checkpoint.json.tmp";
  }
  return !ec && config;
}

void remove_unstarted_run(const RunDirectory& dir) {
  for (const char* f : kUnstartedFiles) fs::remove(dir.root / f);
}

Checkpoint check_resumable_run(const RunDirectory& dir, const YAML::Node& resolved,
                               const std::string& layer, const ParameterSpace& space,
                               Learner& learner, const std::vector<std::string>& input_settings) {
  check_resume_directory(dir.root, "run", dir.config());
  std::error_code ec;
  const ConfigNode saved = ConfigNode::load_file(dir.config().string());
  const std::string difference = first_config_difference(saved.yaml(), resolved, input_settings);
  if (!difference.empty()) {
    throw InputError(dir.config().string(), difference,
                     "the same value as the config given now (a resumed run must keep its config)",
                     "a different value");
  }
  if (fs::exists(dir.result(), ec)) {
    throw InputError(dir.root.string(), "--resume", "an unfinished run",
                     "a finished run (result.yaml exists)");
  }
  Checkpoint c = read_checkpoint(dir.checkpoint());
  const std::string file = dir.checkpoint().string();
  if (c.layer != layer) throw InputError(file, "layer", quote_input(layer), quote_input(c.layer));
  if (c.learner != learner.name()) {
    throw InputError(file, "learner", quote_input(learner.name()), quote_input(c.learner));
  }
  std::vector<std::pair<fs::path, LogPrefix>> logs = {{dir.iterations(), c.iterations_log},
                                                      {dir.trials(), c.trials_log}};
  if (c.timings_log) logs.emplace_back(dir.timings(), *c.timings_log);
  for (const auto& [path, prefix] : logs) {
    const std::uint64_t have = file_size_or_zero(path);
    if (have < prefix.bytes) {
      throw InputError(
          path.string(), "",
          "at least the " + std::to_string(prefix.bytes) + " bytes the checkpoint records",
          std::to_string(have) + " bytes");
    }
  }
  const std::string iterations = read_prefix(dir.iterations(), c.iterations_log.bytes);
  const std::string trials = read_prefix(dir.trials(), c.trials_log.bytes);
  const IterationLogTotals totals = read_iteration_log(iterations, dir.iterations().string());
  cross_check(dir, c, totals);
  const std::int64_t trial_lines = count_trial_lines(trials, c.iterations, dir.trials().string());
  if (trial_lines != c.trials) {
    throw InputError(
        file, "trials_bytes",
        "the length of the " + std::to_string(c.trials) + " trial lines of the recorded iterations",
        std::to_string(c.trials_log.bytes) + " bytes holding " + std::to_string(trial_lines) +
            " lines");
  }
  if (c.iterations == 0 && c.learner_state != learner.state()) {
    throw InputError(file, "learner_state",
                     "the state a fresh run of this config starts from (no iteration is recorded)",
                     "another state");
  }
  try {
    learner.restore(c.learner_state);
  } catch (const std::invalid_argument& e) {
    throw InputError(file, "learner_state",
                     "a state of learner '" + learner.name() + "' for this space",
                     std::string("one that does not fit: ") + e.what());
  }
  check_learner_state(dir, c, space, totals, learner);
  if (c.unverified) return c;
  check_checkpoint_digest(dir.checkpoint(), c);
  check_prefix_digest(dir.iterations(), iterations, c.iterations_log);
  check_prefix_digest(dir.trials(), trials, c.trials_log);
  check_prefix_digest(dir.timings(), read_prefix(dir.timings(), c.timings_log->bytes),
                      *c.timings_log);
  return c;
}

std::vector<std::string> update_moved_inputs(const RunDirectory& dir, const YAML::Node& resolved,
                                             const std::vector<std::string>& input_settings) {
  if (input_settings.empty()) return {};
  const ConfigNode saved = ConfigNode::load_file(dir.config().string());
  YAML::Node config = YAML::Clone(saved.yaml());
  std::vector<std::string> moved;
  for (const std::string& s : input_settings) {
    const YAML::Node now = resolved["task"][s];
    if (!config["task"][s].IsScalar() || config["task"][s].Scalar() != now.Scalar()) {
      config["task"][s] = now.Scalar();
      moved.push_back(s);
    }
  }
  if (!moved.empty()) write_file_atomically(dir.config(), to_yaml_text(config));
  return moved;
}

void truncate_logs(const RunDirectory& dir, const Checkpoint& c) {
  std::vector<std::pair<fs::path, std::uint64_t>> logs = {
      {dir.iterations(), c.iterations_log.bytes}, {dir.trials(), c.trials_log.bytes}};
  if (c.timings_log) logs.emplace_back(dir.timings(), c.timings_log->bytes);
  for (const auto& [path, bytes] : logs) {
    if (!fs::exists(path)) {
      std::ofstream create(path, std::ios::binary);
    }
    fs::resize_file(path, bytes);
  }
  if (!c.timings_log) cut_torn_last_line(dir.timings());
}

}  // namespace laylearn
