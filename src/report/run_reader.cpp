#include "report/run_reader.hpp"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <fstream>
#include <iterator>
#include <string_view>

#include "core/config_node.hpp"
#include "core/errors.hpp"
#include "core/excerpt.hpp"
#include "core/format.hpp"
#include "core/jsonl_log.hpp"
#include "core/run_log_records.hpp"

namespace laylearn {
namespace fs = std::filesystem;
namespace {

using json = nlohmann::json;

std::vector<double> trial_values(const LoggedPolicy& policy) {
  std::vector<double> v;
  for (const LoggedTrial& t : policy.trials) v.push_back(t.value);
  return v;
}

// A log's records (core/run_log_records.hpp); none for a log not written yet.
template <class Record>
std::vector<Record> read_records(const fs::path& file) {
  if (!fs::exists(file)) return {};
  return read_log_records<Record>(file);
}

// Every boolean of the trials' detail, counted (a trial without the flag counts as false),
// sorted by name.
std::vector<OutcomeCount> outcome_counts(const std::vector<TrialRecord>& trials) {
  std::vector<OutcomeCount> out;
  long learning = 0, final_trials = 0;
  for (const TrialRecord& t : trials) (t.final() ? final_trials : learning) += 1;
  for (const TrialRecord& t : trials) {
    const auto& d = t.outcome.detail;
    if (!d.is_object()) continue;
    const bool final = t.final();
    for (const auto& [key, value] : d.items()) {
      if (!value.is_boolean()) continue;
      auto it = std::find_if(out.begin(), out.end(),
                             [&](const OutcomeCount& c) { return c.name == key; });
      if (it == out.end()) {
        out.push_back({key, 0, learning, 0, final_trials});
        it = out.end() - 1;
      }
      (final ? it->final_count : it->learning) += value.get<bool>() ? 1 : 0;
    }
  }
  // By name: trials.jsonl holds trials in the order they finished, which depends on the robots.
  std::sort(out.begin(), out.end(),
            [](const OutcomeCount& a, const OutcomeCount& b) { return a.name < b.name; });
  return out;
}

}  // namespace

LayerReport read_layer(const fs::path& layer_dir, const std::string& name,
                       const std::string& status) {
  LayerReport r;
  r.name = name;
  r.status = status;
  r.dir = layer_dir;
  if (!fs::exists(layer_dir / "config.yaml")) return r;  // not begun
  const ConfigNode config = ConfigNode::load_file((layer_dir / "config.yaml").string());
  r.task = config.at("task").at("name").as_string();
  r.learner = config.at("learner").at("name").as_string();
  if (const auto reopen = config.at("task").get("reopen")) {
    for (const std::string& setting : reopen->keys()) {
      for (const ConfigNode& p : reopen->at(setting).items()) {
        r.reopened.push_back(setting + "." + p.as_string());
      }
    }
    if (const auto concurrent = config.at("task").get("concurrent")) {
      for (const std::string& setting : concurrent->keys()) {
        const ConfigNode c = concurrent->at(setting);
        r.concurrent.push_back(setting + ": one trial per " + c.at("every").as_string() +
                               ", weight " + c.at("weight").as_string());
      }
    }
    if (const auto hold = config.at("task").get("hold"); hold && hold->is_scalar()) {
      // In a stack, the upper result's place in the stack's folder (layers/<upper>/result.yaml).
      const fs::path held = hold->as_string();
      const fs::path rel =
          held.lexically_relative(fs::absolute(layer_dir).parent_path().parent_path());
      r.held = !rel.empty() && *rel.begin() != ".." ? rel.string() : held.string();
    } else if (hold) {
      r.held = "inline";
    }
    std::error_code ec;
    std::vector<fs::path> parts;
    if (fs::is_directory(layer_dir / "parts", ec)) {
      for (const auto& f : fs::directory_iterator(layer_dir / "parts")) {
        if (f.path().extension() == ".yaml") parts.push_back(f.path());
      }
    }
    std::sort(parts.begin(), parts.end());
    for (const fs::path& f : parts) {
      const ConfigNode part = ConfigNode::load_file(f.string());
      if (!part.has("refined_by") || !part.has("score")) continue;
      r.refined.push_back({part.at("layer").as_string(), part.at("score_unit").as_string(),
                           part.at("score").as_double(),
                           part.at("score_of_the_original").as_double(),
                           static_cast<long>(part.at("trials").as_int())});
    }
  }
  for (const ConfigNode& d : config.at("space").items()) {
    r.policy.push_back({d.at("name").as_string(), d.get_string("unit", ""),
                        d.at("initial").as_double(), std::nullopt});
  }
  const std::vector<TrialRecord> trials = read_records<TrialRecord>(layer_dir / "trials.jsonl");
  std::vector<double> all, final_values;
  for (const TrialRecord& t : trials) {
    all.push_back(t.outcome.value);
    if (t.final()) final_values.push_back(all.back());
  }
  r.binary = !all.empty() && all_binary(all);
  r.outcomes = outcome_counts(trials);

  const fs::path result = layer_dir / "result.yaml";
  if (fs::exists(result)) {
    const ConfigNode res = ConfigNode::load_file(result.string());
    for (PolicyRow& row : r.policy) row.final_value = res.at("policy").at(row.name).as_double();
    r.score_unit = res.get_string("score_unit", "");
    r.iterations = res.get_int("iterations", 0);
    r.trials = res.get_int("trials", 0);
    r.robot_seconds = res.get_double("robot_seconds", 0);
    if (!final_values.empty()) {
      r.final_score =
          ScoreEstimate{res.at("score").as_double(), static_cast<long>(final_values.size()),
                        interval95(final_values, r.binary)};
    }
    r.status = "finished";
  }
  for (const IterationRecord& it : read_records<IterationRecord>(layer_dir / "iterations.jsonl")) {
    CurvePoint p;
    p.iteration = static_cast<long>(it.iteration);
    std::vector<double> values;
    if (const LoggedPolicy* base = it.base_policy()) {
      p.source = "base";
      p.score = base->score;
      values = trial_values(*base);
    } else if (!it.policies.empty()) {
      p.source = "batch mean";
      double sum = 0;
      for (const LoggedPolicy& pol : it.policies) {
        sum += pol.score;
        const auto v = trial_values(pol);
        values.insert(values.end(), v.begin(), v.end());
      }
      p.score = sum / static_cast<double>(it.policies.size());
    }
    p.trials = static_cast<long>(values.size());
    p.ci95 = interval95(values, r.binary);
    r.curve.push_back(p);
    if (r.status != "finished") {
      r.iterations = p.iteration + 1;
      for (const LoggedPolicy& pol : it.policies) {
        for (const LoggedTrial& t : pol.trials) {
          ++r.trials;
          r.robot_seconds += t.robot_seconds;
        }
      }
    }
  }
  if (fs::exists(layer_dir / "traces.jsonl")) r.traces.push_back(layer_dir / "traces.jsonl");
  if (fs::is_directory(layer_dir / "traces")) {
    std::vector<fs::path> found;
    for (const auto& f : fs::directory_iterator(layer_dir / "traces")) {
      if (f.path().extension() == ".jsonl") found.push_back(f.path());
    }
    std::sort(found.begin(), found.end());
    r.traces.insert(r.traces.end(), found.begin(), found.end());
  }
  return r;
}

RunReport read_run(const fs::path& dir) {
  RunReport run;
  run.dir = dir;
  const fs::path manifest = dir / "manifest.json";
  try {
    if (fs::exists(manifest)) {
      run.kind = "stack";
      std::ifstream in(manifest, std::ios::binary);
      const json m = json::parse(in);
      const ConfigNode experiment = ConfigNode::load_file((dir / "experiment.yaml").string());
      run.seed = experiment.at("seed").as_int();
      for (const json& l : m.at("layers")) {
        // A layer's folder is DIR/layers/<name>, and its name becomes the name of its plot.
        const std::string name = l.at("name").get<std::string>();
        if (!is_plain_folder_name(name))
          throw InputError(manifest.string(), "layers[].name", kFolderNameRule, quote_input(name));
        LayerReport r =
            read_layer(dir / "layers" / name, name, l.at("status").get<std::string>());
        for (const json& u : l.at("uses")) {
          r.uses.push_back(u.at("as").get<std::string>() + " <- " +
                           u.at("layer").get<std::string>());
        }
        run.layers.push_back(std::move(r));
      }
    } else if (fs::exists(dir / "config.yaml")) {
      run.kind = "learn";
      const ConfigNode config = ConfigNode::load_file((dir / "config.yaml").string());
      run.seed = config.at("seed").as_int();
      const ConfigNode layer = config.at("layer");
      if (!is_plain_folder_name(layer.as_string())) layer.fail(kFolderNameRule);
      run.layers.push_back(read_layer(dir, layer.as_string(), "running"));
    } else {
      throw InputError(dir.string(), "", "a run directory (manifest.json or config.yaml)",
                       fs::is_directory(dir) ? "neither" : "no such directory");
    }
  } catch (const json::exception& e) {
    throw InputError(dir.string(), "", "run files that parse",
                     "a bad file: " + json_error_text(e.what()));
  }
  return run;
}

}  // namespace laylearn
