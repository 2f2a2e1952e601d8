#include "layered/run_directory.hpp"

#include <nlohmann/json.hpp>

#include <fstream>
#include <stdexcept>
#include <string>

#include "core/config_node.hpp"
#include "core/errors.hpp"
#include "layered/learn_config.hpp"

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

// The iteration log up to the checkpoint must be exactly the iterations it claims.
void check_iteration_log(const RunDirectory& dir, const Checkpoint& c) {
  const std::string text = read_prefix(dir.iterations(), c.iterations_bytes);
  std::int64_t n = 0;
  std::size_t pos = 0;
  while (pos < text.size()) {
    const std::size_t end = text.find('\n', pos);
    if (end == std::string::npos) break;
    const auto j = nlohmann::json::parse(text.substr(pos, end - pos), nullptr, false);
    if (j.is_discarded() || !j.is_object() || !j.contains("iteration") ||
        !j["iteration"].is_number_integer() || j["iteration"].get<std::int64_t>() != n) {
      throw InputError(dir.iterations().string(), "",
                       "iteration " + std::to_string(n) + " on line " + std::to_string(n + 1),
                       "a line that is not it (the log does not match the checkpoint)");
    }
    ++n;
    pos = end + 1;
  }
  if (pos != text.size() || n != c.iterations) {
    throw InputError(
        dir.checkpoint().string(), "iterations_bytes",
        "the length of " + std::to_string(c.iterations) + " whole lines of iterations.jsonl",
        std::to_string(c.iterations_bytes) + " bytes holding " + std::to_string(n) + " lines");
  }
}

}  // namespace

void check_new_run_directory(const RunDirectory& dir) {
  std::error_code ec;
  if (!fs::exists(dir.root, ec)) return;
  if (!fs::is_directory(dir.root, ec)) {
    throw InputError(dir.root.string(), "--out", "a new or empty directory",
                     "a file that is not a directory");
  }
  if (fs::exists(dir.config(), ec) || fs::exists(dir.checkpoint(), ec) ||
      fs::exists(dir.iterations(), ec)) {
    throw InputError(dir.root.string(), "--out",
                     "a new or empty directory (add --resume to continue the run in it)",
                     "a directory that already holds a run");
  }
  if (!fs::is_empty(dir.root, ec)) {
    throw InputError(dir.root.string(), "--out", "a new or empty directory",
                     "a directory holding other files");
  }
}

Checkpoint check_resumable_run(const RunDirectory& dir, const YAML::Node& resolved,
                               const std::string& layer, Learner& learner) {
  std::error_code ec;
  if (!fs::is_directory(dir.root, ec)) {
    throw InputError(dir.root.string(), "--resume", "a run directory to resume",
                     "no such directory");
  }
  const ConfigNode saved = ConfigNode::load_file(dir.config().string());
  const std::string difference = first_config_difference(saved.yaml(), resolved);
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
  if (c.layer != layer) throw InputError(file, "layer", "'" + layer + "'", "'" + c.layer + "'");
  if (c.learner != learner.name()) {
    throw InputError(file, "learner", "'" + learner.name() + "'", "'" + c.learner + "'");
  }
  for (const auto& [path, bytes] :
       {std::pair{dir.iterations(), c.iterations_bytes}, {dir.trials(), c.trials_bytes}}) {
    const std::uint64_t have = file_size_or_zero(path);
    if (have < bytes) {
      throw InputError(path.string(), "",
                       "at least the " + std::to_string(bytes) + " bytes the checkpoint records",
                       std::to_string(have) + " bytes");
    }
  }
  check_iteration_log(dir, c);
  try {
    learner.restore(c.learner_state);
  } catch (const std::invalid_argument& e) {
    throw InputError(file, "learner_state",
                     "a state of learner '" + learner.name() + "' for this space",
                     std::string("one that does not fit: ") + e.what());
  }
  return c;
}

void truncate_logs(const RunDirectory& dir, const Checkpoint& c) {
  for (const auto& [path, bytes] :
       {std::pair{dir.iterations(), c.iterations_bytes}, {dir.trials(), c.trials_bytes}}) {
    if (!fs::exists(path)) {
      std::ofstream create(path, std::ios::binary);
    }
    fs::resize_file(path, bytes);
  }
}

}  // namespace laylearn
