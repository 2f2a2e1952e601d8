#include "layered/stack.hpp"

#include <algorithm>
#include <condition_variable>
#include <exception>
#include <map>
#include <mutex>
#include <optional>
#include <thread>

#include "core/atomic_file.hpp"
#include "core/config_node.hpp"
#include "core/errors.hpp"
#include "core/excerpt.hpp"
#include "core/format.hpp"
#include "core/output_directory.hpp"
#include "core/policy_file.hpp"
#include "core/prefixed_lines.hpp"
#include "core/run_log_records.hpp"
#include "core/sha256.hpp"
#include "eval/backend.hpp"
#include "eval/measurement.hpp"
#include "eval/robot_pool.hpp"
#include "runs/checkpoint.hpp"
#include "runs/learning_observer.hpp"
#include "runs/learning_run.hpp"
#include "tasks/reopened_task.hpp"
#include "tasks/task_registry.hpp"

namespace laylearn {
namespace fs = std::filesystem;
namespace {

Manifest fresh_manifest(const Experiment& e) {
  Manifest m;
  for (const Layer& l : e.layers) {
    ManifestLayer entry{l.name, l.config.task.at("name").as_string(),
                        l.config.learner.at("name").as_string(), l.uses, LayerStatus::pending,
                        std::nullopt, {}, std::nullopt, {}};
    if (!l.reopen.empty()) {
      entry.parts.push_back({l.name, std::nullopt});
      for (const LayerReopen& r : l.reopen) entry.parts.push_back({r.layer, std::nullopt});
    }
    m.layers.push_back(std::move(entry));
  }
  return m;
}

void check_new_stack_directory(const StackDirectory& dir) {
  check_new_output_directory(dir.root, "stack run", {dir.experiment(), dir.manifest()});
}

// How to leave a stack that cannot be resumed, for the end of a refusal.
std::string start_over(const StackDirectory& dir) {
  return "; to start over, run the experiment into a new --out (or remove " + dir.root.string() +
         ")";
}

std::string uses_text(const std::vector<LayerUse>& uses) {
  std::string s;
  for (const LayerUse& u : uses) s += (s.empty() ? "" : ", ") + u.layer + " as " + u.setting;
  return "[" + s + "]";
}

std::string parts_text(const std::vector<ManifestPart>& parts) {
  std::string s;
  for (const ManifestPart& p : parts) s += (s.empty() ? "" : ", ") + p.layer;
  return "[" + s + "]";
}

// A result.yaml beside a layer the manifest does not record as finished is kept only when it is
// the one the layer's run wrote: its checkpoint names the result's SHA-256 before writing it (a
// stack ending between the result and the manifest leaves exactly that).
void check_unrecorded_result(const StackDirectory& dir, const ManifestLayer& l,
                             std::ostream& progress) {
  std::error_code ec;
  const fs::path result = dir.root / l.result();
  if (!fs::exists(result, ec)) return;
  const std::string what = "the result layer '" + l.name + "' wrote, recorded in " +
                           (dir.root / l.dir() / "checkpoint.json").string() +
                           " (manifest.json has the layer " + to_string(l.status) + ")";
  const fs::path checkpoint = dir.root / l.dir() / "checkpoint.json";
  if (!fs::exists(checkpoint, ec)) {
    throw InputError(result.string(), "", what, "a result without a checkpoint" + start_over(dir));
  }
  const Checkpoint c = read_checkpoint(checkpoint);
  check_checkpoint_digest(checkpoint, c);
  if (c.unverified) {
    progress << "warning: " << checkpoint.string()
             << " is of format 1 and does not record its result: " << result.string()
             << " is taken as it is" << std::endl;
    return;
  }
  const std::string hash = sha256_file(result);
  if (!c.result_sha256 || *c.result_sha256 != hash) {
    throw InputError(result.string(), "", what + ": sha256 " + c.result_sha256.value_or("none"),
                     "a file with sha256 " + hash + start_over(dir));
  }
}

// The SHA-256 of layer k's entry in the resolved experiment: what its result is made from,
// besides the lower results it uses.
std::string layer_config_sha256(const YAML::Node& resolved, std::size_t k) {
  return sha256_hex(to_yaml_text(resolved["layers"][k]));
}

// Which layers of a resumed stack are stale, and why, in training order. A layer is stale when
// its entry of the experiment changed (or the experiment's seed did), when the manifest records it
// as stale (a re-learning was interrupted) or as made from another config or other lower results
// than it has now, or when it uses a stale layer. The layers themselves (names, order) must stay.
struct Staleness {
  std::vector<std::string> layers;
  std::map<std::string, std::string> why;
  std::string first_key;  // the first changed key of the experiment, if any
  bool contains(const std::string& name) const { return why.contains(name); }
};

Staleness find_stale(const StackDirectory& dir, const YAML::Node& saved,
                     const YAML::Node& resolved, const Experiment& e,
                     const std::optional<Manifest>& manifest) {
  Staleness st;
  const std::string file = dir.experiment().string();
  std::vector<std::string> saved_names, names;
  if (saved["layers"].IsSequence()) {
    for (const YAML::Node& l : saved["layers"]) {
      saved_names.push_back(l["name"].IsScalar() ? l["name"].Scalar() : "?");
    }
  }
  for (const Layer& l : e.layers) names.push_back(l.name);
  if (saved_names != names) {
    throw InputError(file, "layers",
                     "the layers of the experiment given now, in its order {" + join(names, ", ") +
                         "} (a resumed stack keeps its layers)",
                     "{" + join(saved_names, ", ") + "}" + start_over(dir));
  }
  const auto mark = [&](const std::string& name, const std::string& why) {
    if (!st.why.contains(name)) st.why[name] = why;
  };
  YAML::Node a = YAML::Clone(saved), b = YAML::Clone(resolved);
  a.remove("layers");
  b.remove("layers");
  const std::string top = first_config_difference(a, b);
  st.first_key = top;
  for (std::size_t k = 0; k < e.layers.size(); ++k) {
    const std::string& name = e.layers[k].name;
    if (!top.empty()) mark(name, "the experiment's " + top + " changed");
    const std::string d = first_config_difference(saved["layers"][k], resolved["layers"][k]);
    if (!d.empty()) {
      const std::string key = "layers[" + std::to_string(k) + "]." + d;
      if (st.first_key.empty()) st.first_key = key;
      mark(name, "its config changed at " + key);
    }
  }
  std::map<std::string, std::string> result_hash;
  if (manifest) {
    for (const ManifestLayer& l : manifest->layers) {
      if (l.result_sha256) result_hash[l.name] = *l.result_sha256;
    }
    for (std::size_t k = 0; k < manifest->layers.size() && k < e.layers.size(); ++k) {
      const ManifestLayer& l = manifest->layers[k];
      if (l.status == LayerStatus::stale) {
        mark(l.name, "manifest.json records it as stale (its re-learning was interrupted)");
      }
      if (l.status != LayerStatus::finished || !l.config_sha256) continue;
      if (*l.config_sha256 != layer_config_sha256(resolved, k)) {
        mark(l.name, "its result was made from another config (manifest.json's config_sha256)");
      }
      for (const auto& [lower, hash] : l.inputs) {
        const auto it = result_hash.find(lower);
        if (it == result_hash.end() || it->second != hash) {
          mark(l.name, "its result was made from another result of layer '" + lower + "'");
        }
      }
    }
  }
  // Upwards: a layer made from a stale layer's result is stale too (training order puts every
  // layer after those it uses).
  for (const Layer& l : e.layers) {
    for (const LayerUse& u : l.uses) {
      if (st.contains(u.layer)) mark(l.name, "it uses layer '" + u.layer + "', which is stale");
    }
    if (st.contains(l.name)) st.layers.push_back(l.name);
  }
  return st;
}

std::string stale_text(const Staleness& st) {
  std::string s;
  for (const std::string& n : st.layers) {
    s += (s.empty() ? "" : "; ") + ("'" + n + "' (" + st.why.at(n) + ")");
  }
  return s;
}

// Everything --resume needs checked before a file changes: the same layers, each either stale
// (to be re-learned when `relearn` allows it, refused otherwise) or with the same config (robots
// aside); a manifest of the same layers; every frozen result of a layer that is not stale still
// the one that was frozen, and every result not yet recorded the one its layer wrote.
Manifest check_resumable_stack(const StackDirectory& dir, const YAML::Node& resolved,
                               const Experiment& e, bool relearn, std::ostream& progress,
                               Staleness& stale) {
  check_resume_directory(dir.root, "stack run", dir.experiment());
  std::error_code ec;
  const ConfigNode saved = ConfigNode::load_file(dir.experiment().string());
  std::optional<Manifest> recorded;
  if (fs::exists(dir.manifest(), ec)) recorded = read_manifest(dir.manifest());
  stale = find_stale(dir, saved.yaml(), resolved, e, recorded);
  if (!stale.layers.empty() && !relearn) {
    throw InputError(dir.experiment().string(), stale.first_key,
                     "the same value as the experiment given now (a resumed stack keeps its "
                     "config; laylearn run --resume without --no-relearn re-learns the stale "
                     "layers: " + stale_text(stale) + ")",
                     "a different value");
  }
  const Manifest fresh = fresh_manifest(e);
  if (!fs::exists(dir.manifest(), ec)) {
    // Killed between experiment.yaml and the first manifest: nothing has started. With layer
    // folders but no manifest, nothing says which results are frozen.
    const fs::path layers = dir.root / "layers";
    if (fs::exists(layers, ec) && !fs::is_empty(layers, ec)) {
      throw InputError(
          dir.manifest().string(), "",
          "the stack's manifest (which layers are finished, and the SHA-256 of each "
          "frozen result)",
          "no such file, while " + layers.string() + " holds layers" + start_over(dir));
    }
    return fresh;
  }
  Manifest m = *recorded;
  const std::string file = dir.manifest().string();
  if (m.layers.size() != fresh.layers.size()) {
    throw InputError(file, "layers", std::to_string(fresh.layers.size()) + " layers",
                     std::to_string(m.layers.size()) + start_over(dir));
  }
  // Layers that do not use one another may learn at the same time (run_stack), so a finished
  // layer may sit above an unfinished one in the list; only a layer it uses must be finished.
  std::map<std::string, bool> finished;
  for (const ManifestLayer& l : m.layers) finished[l.name] = l.status == LayerStatus::finished;
  for (std::size_t i = 0; i < m.layers.size(); ++i) {
    const ManifestLayer& l = m.layers[i];
    const ManifestLayer& want = fresh.layers[i];
    const std::string key = "layers[" + std::to_string(i) + "]";
    if (l.name != want.name) {
      throw InputError(file, key + ".name", quote_input(want.name),
                       quote_input(l.name) + start_over(dir));
    }
    // A stale layer is re-learned from its new config: what its old run left is set aside.
    if (stale.contains(l.name)) continue;
    if (l.task != want.task || l.learner != want.learner ||
        uses_text(l.uses) != uses_text(want.uses) ||
        parts_text(l.parts) != parts_text(want.parts)) {
      throw InputError(file, key,
                       "layer '" + want.name + "' as experiment.yaml has it (task " + want.task +
                           ", learner " + want.learner + ", uses " + uses_text(want.uses) + ")",
                       "task " + l.task + ", learner " + l.learner + ", uses " + uses_text(l.uses) +
                           start_over(dir));
    }
    if (l.status != LayerStatus::finished) {
      check_unrecorded_result(dir, l, progress);
      continue;
    }
    for (const LayerUse& u : l.uses) {
      if (!finished[u.layer]) {
        throw InputError(file, key + ".status",
                         "not finished while layer '" + u.layer + "', which it uses, is not",
                         "finished" + start_over(dir));
      }
    }
    const fs::path result = dir.root / l.result();
    if (!fs::exists(result, ec)) {
      throw InputError(result.string(), "", "the frozen result of layer '" + l.name + "'",
                       "no such file" + start_over(dir));
    }
    const std::string hash = sha256_file(result);
    if (!l.result_sha256 || *l.result_sha256 != hash) {
      throw InputError(
          result.string(), "",
          "the frozen result recorded in manifest.json for layer '" + l.name + "' (sha256 " +
              l.result_sha256.value_or("?") + ")",
          "a changed file (sha256 " + hash + "); put the frozen result back" + start_over(dir));
    }
    for (const ManifestPart& p : l.parts) {
      const fs::path part = dir.root / l.part(p.layer);
      const std::string what = "the frozen part '" + p.layer + "' of layer '" + l.name +
                               "' recorded in manifest.json (sha256 " +
                               p.result_sha256.value_or("?") + ")";
      if (!fs::exists(part, ec)) throw InputError(part.string(), "", what, "no such file" + start_over(dir));
      const std::string part_hash = sha256_file(part);
      if (!p.result_sha256 || *p.result_sha256 != part_hash) {
        throw InputError(part.string(), "", what,
                         "a changed file (sha256 " + part_hash + "); put it back" + start_over(dir));
      }
    }
  }
  return m;
}

// Sets the stale layers aside so they are learned again from the experiment given now, in an
// order that no interruption can turn into a mix of old and new: (1) the manifest marks them
// stale (a later resume treats them as stale whatever experiment.yaml says); (2) their folders
// move to DIR/stale/<layer>-<n>; (3) experiment.yaml becomes the new experiment; (4) the
// manifest has them pending.
void retire_stale(const StackDirectory& dir, Manifest& m, const Manifest& fresh,
                  const Staleness& st, const YAML::Node& resolved, std::ostream& progress) {
  if (st.layers.empty() && !st.first_key.empty()) {
    throw std::logic_error("retire_stale: a changed experiment without stale layers");
  }
  if (st.layers.empty()) return;
  progress << "stale: " << stale_text(st) << std::endl;
  for (const std::string& name : st.layers) {
    if (ManifestLayer* l = m.find(name)) l->status = LayerStatus::stale;
  }
  if (fs::exists(dir.manifest())) write_manifest(dir.manifest(), m);
  for (const std::string& name : st.layers) {
    const fs::path from = dir.layer(name);
    if (!fs::exists(from)) continue;
    fs::path to;
    for (int k = 1;; ++k) {
      to = dir.root / "stale" / (name + "-" + std::to_string(k));
      if (!fs::exists(to)) break;
    }
    fs::create_directories(to.parent_path());
    fs::rename(from, to);
    progress << "  layer '" << name << "': its earlier run is now " << to.string() << std::endl;
  }
  write_file_atomically(dir.experiment(), to_yaml_text(resolved));
  for (const std::string& name : st.layers) {
    ManifestLayer* l = m.find(name);
    const auto it = std::find_if(fresh.layers.begin(), fresh.layers.end(),
                                 [&](const ManifestLayer& f) { return f.name == name; });
    if (l != nullptr && it != fresh.layers.end()) *l = *it;
  }
  if (m.layers.empty()) m = fresh;
  write_manifest(dir.manifest(), m);
}

// A finished layer is never changed again: read-only, and its fingerprint in the manifest.
std::string freeze(const fs::path& result) {
  fs::permissions(result, fs::perms::owner_read | fs::perms::group_read | fs::perms::others_read,
                  fs::perm_options::replace);
  return sha256_file(result);
}

std::string describe(const Layer& l, std::size_t k, std::size_t n) {
  std::string s = "layer " + std::to_string(k) + "/" + std::to_string(n) + " '" + l.name +
                  "': task " + l.config.task.at("name").as_string() + ", learner " +
                  l.config.learner.at("name").as_string();
  for (const LayerUse& u : l.uses) s += ", " + u.setting + " <- layer '" + u.layer + "'";
  if (l.refine) {
    std::vector<std::string> names;
    for (const Dimension& d : l.reopen.at(0).parameters) names.push_back(d.name);
    if (l.refine->seam) {
      return s + ", joining layer '" + l.refine->layer + "' to layer '" + l.refine->in +
             "''s task at the seam: learning {" + join(names, ", ") + "} of '" + l.refine->layer +
             "' and {" + join(l.config.space.names(), ", ") + "} of '" + l.refine->in +
             "', the rest held";
    }
    return s + ", refining {" + join(names, ", ") + "} of layer '" + l.refine->layer +
           "' in layer '" + l.refine->in + "''s task, its policy held";
  }
  for (const LayerReopen& r : l.reopen) {
    std::vector<std::string> names;
    for (const Dimension& d : r.parameters) names.push_back(d.name);
    s += ", re-opening {" + join(names, ", ") + "} of layer '" + r.layer + "'";
  }
  if (l.concurrent) {
    s += " from its " + std::string(l.concurrent->from_initial ? "initial" : "learned") +
         " policy, concurrently: each candidate also scored in layer '" + l.reopen.at(0).layer +
         "''s own task, one trial per " + std::to_string(l.concurrent->every) + ", with weight " +
         fmt_num(l.concurrent->weight);
  }
  return s;
}

// A layer that re-opened lower parameters leaves its joint result split in two kinds of
// frozen files beside it: its own parameters (parts/<layer>.yaml, in its own space) and each lower
// layer's result with the re-opened parameters as it learned them (parts/<lower>.yaml, in the
// lower layer's space, the refined lower result), measured in the lower layer's own task on the
// trials of the lower layer's final evaluation (same seed, same number), so its score stands
// beside the score of the lower layer's own result; each of those trials goes to
// parts/<lower>-trials.jsonl. Written again, identically, when a stack resumes between the
// result and the manifest.
struct PartsPlan {
  LearnConfig joint;  // the layer's config with its inputs and the joint space
  std::vector<std::pair<const Layer*, LearnConfig>> lowers;  // each re-opened lower layer's
};

// Reads the experiment's tree: call it holding the stack's lock when layers learn at the same
// time. The configs it returns are the caller's own.
PartsPlan plan_parts(const Experiment& e, const Layer& layer,
                     const std::map<std::string, fs::path>& handed) {
  PartsPlan plan{with_inputs(layer, handed), {}};
  for (const LayerReopen& r : layer.reopen) {
    for (const Layer& l : e.layers) {
      if (l.name != r.layer) continue;
      LearnConfig c = with_inputs(l, handed);
      c.learner = c.learner.clone();
      plan.lowers.emplace_back(&l, std::move(c));
    }
  }
  return plan;
}

// `results`: every layer's result.yaml; `handed`: what each layer hands the layers that use it.
void write_parts(const PartsPlan& plan, const Experiment& e, const Layer& layer,
                 const StackDirectory& dir, const std::map<std::string, fs::path>& results,
                 const std::map<std::string, fs::path>& handed, RobotPool* pool,
                 std::ostream& progress) {
  const Policy policy = read_policy_file(results.at(layer.name).string(), plan.joint.space);
  // The joint policy split as the re-opened task itself splits it (tasks/reopened_task.hpp).
  const ReopenedSplit split =
      split_reopened_policy(plan.joint.task, plan.joint.space, policy, plan.joint.dir());
  fs::create_directories(dir.root / layer_dir(layer.name) / "parts");
  write_policy_file(dir.root / layer_part(layer.name, layer.name), split.own_space, split.own,
                    {{"task", layer.config.task.at("name").as_string()},
                     {"layer", layer.name},
                     {"part_of", layer_result(layer.name)}});
  for (std::size_t i = 0; i < layer.reopen.size(); ++i) {
    const LayerReopen& r = layer.reopen[i];
    const auto& [lower, config] = plan.lowers.at(i);
    const fs::path original = handed.at(r.layer);
    const auto part =
        std::find_if(split.lowers.begin(), split.lowers.end(),
                     [&](const ReopenedSplit::Lower& l) { return l.setting == r.setting; });
    if (part == split.lowers.end()) throw std::logic_error("write_parts: no part for " + r.setting);
    nlohmann::json named = nlohmann::json::object();
    for (const auto& [name, value] : part->policy) named[name] = value;
    const Policy refined = config.space.from_json(named, original.string());
    // The lower layer's own final evaluation: its seed, its number of trials.
    const std::unique_ptr<Task> task = make_task(config.task, config.space, config.dir());
    const EvalJob job{refined, config.final_trials, Seed(e.seed).child(r.layer).child("final")};
    std::unique_ptr<Evaluator> evaluator;
    if (pool != nullptr) {
      evaluator = std::make_unique<PoolEvaluator>(*pool, *task);
    } else {
      evaluator = MeasuringRobots(*task, config.backend, config.task, config.dir(), config.robots,
                                  &progress)
                      .evaluator;
    }
    const EvalResult measured = evaluator->evaluate(std::span(&job, 1), {})[0];
    std::string trials;
    for (std::size_t t = 0; t < measured.trials.size(); ++t) {
      const TrialOutcome& o = measured.trials[t];
      nlohmann::ordered_json line = {{"trial", t}};
      LoggedTrial::of(o).write_into(line);
      trials += line.dump() + "\n";
    }
    write_file_atomically(dir.root / layer_dir(layer.name) / "parts" / (r.layer + "-trials.jsonl"), trials);
    const ConfigNode own_result = ConfigNode::load_file(original.string());
    const double before = own_result.at("score").as_double();
    write_policy_file(dir.root / layer_part(layer.name, r.layer), config.space, refined,
                      {{"task", task->name()},
                       {"layer", r.layer},
                       {"refined_by", layer.name},
                       {"part_of", layer_result(layer.name)},
                       {"score", measured.score},
                       {"score_unit", task->score_unit()},
                       {"trials", std::int64_t{config.final_trials}},
                       {"robot_seconds", measured.robot_seconds},
                       {"score_of_the_original", before},
                       {"measured_on", "the trials of layer '" + r.layer +
                                           "''s final evaluation (the same seed and number)"}});
    progress << "  layer '" << r.layer << "' as layer '" << layer.name
             << "' refined it: score " << fmt_num(measured.score) << " (" << task->score_unit()
             << ") over " << config.final_trials << " trials; its own result: "
             << fmt_num(before) << std::endl;
  }
}

}  // namespace

Experiment read_experiment(const StackRequest& req) {
  Experiment e = read_experiment(req.config);
  if (req.seed) e.seed = *req.seed;
  if (req.robots) e.robots = robots_override(*req.robots);
  for (Layer& l : e.layers) {
    l.config.seed = e.seed;
    l.config.robots = e.robots;
    l.config.backend = apply_backend_override(l.config.backend, req.backend);
  }
  return e;
}

StackSummary run_stack(const StackRequest& req, std::ostream& progress,
                       LearningObserver* observer) {
  return run_stack(read_experiment(req), req.out,
                   {.resume = req.resume, .relearn_stale = req.relearn_stale}, progress,
                   observer);
}

StackSummary run_stack(const Experiment& e, const fs::path& out, bool resume,
                       std::ostream& progress, LearningObserver* observer) {
  return run_stack(e, out, StackResume{.resume = resume, .relearn_stale = false}, progress,
                   observer);
}

StackSummary run_stack(const Experiment& e, const fs::path& out, StackResume how,
                       std::ostream& progress, LearningObserver* observer) {
  const bool resume = how.resume;
  const YAML::Node resolved = check_experiment(e);
  if (observer != nullptr) {
    std::vector<const LearnConfig*> configs;
    for (const Layer& l : e.layers) configs.push_back(&l.config);
    observer->check(configs);
  }
  const StackDirectory dir{fs::absolute(out).lexically_normal()};
  Manifest manifest;
  if (resume) {
    Staleness stale;
    manifest = check_resumable_stack(dir, resolved, e, how.relearn_stale, progress, stale);
    retire_stale(dir, manifest, fresh_manifest(e), stale, resolved, progress);
  } else {
    check_new_stack_directory(dir);
    manifest = fresh_manifest(e);
    fs::create_directories(dir.root);
    write_file_atomically(dir.experiment(), to_yaml_text(resolved));
    write_manifest(dir.manifest(), manifest);
  }
  std::map<std::string, fs::path> results;
  for (const Layer& l : e.layers) results[l.name] = dir.root / manifest.find(l.name)->result();
  // A refine layer hands the layers above the lower result it refined, not its own result.
  std::map<std::string, fs::path> handed = results;
  for (const Layer& l : e.layers) {
    if (l.refine) handed[l.name] = dir.root / layer_part(l.name, l.refine->layer);
  }

  const std::size_t n = e.layers.size();
  std::vector<StackLayerSummary> summaries(n);
  // Everything below that touches the manifest or writes to `progress` holds `lock`.
  std::mutex lock;
  const auto finish = [&](std::size_t k, bool learned_now) {
    const Layer& layer = e.layers[k];
    ManifestLayer& entry = *manifest.find(layer.name);
    StackLayerSummary& s = summaries[k];
    s = {layer.name, results[layer.name], freeze(results[layer.name]), learned_now};
    entry.config_sha256 = layer_config_sha256(resolved, k);
    entry.inputs.clear();
    for (const LayerUse& u : layer.uses) {
      entry.inputs.emplace_back(u.layer, manifest.find(u.layer)->result_sha256.value_or(""));
    }
    for (ManifestPart& p : entry.parts) p.result_sha256 = freeze(dir.root / entry.part(p.layer));
    entry.status = LayerStatus::finished;
    entry.result_sha256 = s.result_sha256;
    write_manifest(dir.manifest(), manifest);
    progress << "  frozen: " << s.result_file.string() << std::endl;
    for (const ManifestPart& p : entry.parts) {
      progress << "  frozen: " << (dir.root / entry.part(p.layer)).string()
               << (p.layer == layer.name ? " (its own parameters)"
                                         : " (layer '" + p.layer + "' refined)")
               << std::endl;
    }
  };
  // Starts layer k: its config when it has to be learned (now running; whether it resumes in
  // `resume_layer`), nothing when it was finished before.
  const auto begin = [&](std::size_t k, bool& resume_layer) -> std::optional<LearnConfig> {
    const Layer& layer = e.layers[k];
    ManifestLayer& entry = *manifest.find(layer.name);
    const fs::path layer_dir = dir.layer(layer.name);
    progress << describe(layer, k + 1, n) << std::endl;
    if (entry.status == LayerStatus::finished) {
      summaries[k] = {layer.name, results[layer.name], *entry.result_sha256, false};
      progress << "  finished earlier: frozen result " << results[layer.name].string()
               << std::endl;
      return std::nullopt;
    }
    // A result already on disk means the run ended after writing it but before the manifest
    // (check_unrecorded_result made sure it is the layer's own).
    if (fs::exists(results[layer.name])) {
      if (!layer.reopen.empty()) {
        write_parts(plan_parts(e, layer, handed), e, layer, dir, results, handed, nullptr,
                    progress);
      }
      finish(k, false);
      return std::nullopt;
    }
    resume_layer = fs::exists(layer_dir / "checkpoint.json");
    // Without a checkpoint the layer never began an iteration: start it afresh.
    if (!resume_layer) fs::remove_all(layer_dir);
    entry.status = LayerStatus::running;
    write_manifest(dir.manifest(), manifest);
    if (resume_layer) progress << "  resuming from its last checkpoint" << std::endl;
    fs::create_directories(dir.root / "layers");
    // A config of its own (with_inputs copies the task node; the learner's is copied here): a
    // layer learning beside others never reads YAML memory another thread reads.
    LearnConfig config = with_inputs(layer, handed);
    config.learner = config.learner.clone();
    return config;
  };

  // "layer 2/3 'acquisition'": which layer an iteration line is of.
  const auto label = [&](std::size_t k) {
    return "layer " + std::to_string(k + 1) + "/" + std::to_string(n) + " '" + e.layers[k].name +
           "'";
  };

  // With one robot, or robots that are processes or MPI ranks of a layer's own, layers learn
  // one after another.
  bool concurrent = e.robots > 1 && n > 1;
  for (const Layer& l : e.layers) {
    concurrent = concurrent && l.config.backend.kind == BackendKind::threads;
  }
  if (!concurrent) {
    for (std::size_t k = 0; k < n; ++k) {
      bool resume_layer = false;
      const std::optional<LearnConfig> config = begin(k, resume_layer);
      if (!config) continue;
      run_learning(*config, dir.layer(e.layers[k].name), resume_layer, progress,
                   {.pool = nullptr, .observer = observer, .label = label(k)});
      const Layer& layer = e.layers[k];
      if (!layer.reopen.empty()) {
        write_parts(plan_parts(e, layer, handed), e, layer, dir, results, handed, nullptr,
                    progress);
      }
      finish(k, true);
    }
    return {dir.root, summaries};
  }

  // Layers that do not use one another learn at the same time on one pool of robots: a layer
  // starts as soon as the layers it uses are frozen, each layer's trials go to the next free
  // robot (longest job first), so no robot idles while any layer has work. A layer's result is
  // a function of its config and seed alone, whatever learned beside it.
  RobotPool pool(e.robots);
  enum class State { waiting, running, done };
  std::vector<State> state(n, State::waiting);
  std::condition_variable changed;
  std::exception_ptr failure;
  std::vector<std::thread> threads;
  std::unique_lock<std::mutex> held(lock);
  const auto ready = [&](std::size_t k) {
    for (const LayerUse& u : e.layers[k].uses) {
      for (std::size_t j = 0; j < n; ++j) {
        if (e.layers[j].name == u.layer && state[j] != State::done) return false;
      }
    }
    return true;
  };
  for (;;) {
    bool started = true;
    while (started && !failure) {
      started = false;
      for (std::size_t k = 0; k < n; ++k) {
        if (state[k] != State::waiting || !ready(k)) continue;
        bool resume_layer = false;
        std::optional<LearnConfig> config;
        started = true;
        try {
          config = begin(k, resume_layer);
          if (!config) {
            state[k] = State::done;
            continue;
          }
        } catch (...) {
          failure = std::current_exception();
          break;
        }
        state[k] = State::running;
        threads.emplace_back([&, k, config = std::move(*config), resume_layer] {
          std::exception_ptr error;
          try {
            PrefixedLines lines(progress, lock, "[" + e.layers[k].name + "] ");
            run_learning(config, dir.layer(e.layers[k].name), resume_layer, lines,
                         {.pool = &pool, .observer = observer, .label = label(k)});
            const Layer& layer = e.layers[k];
            if (!layer.reopen.empty()) {
              std::optional<PartsPlan> plan;
              {
                const std::lock_guard<std::mutex> guard(lock);
                plan.emplace(plan_parts(e, layer, handed));
              }
              write_parts(*plan, e, layer, dir, results, handed, &pool, lines);
            }
          } catch (...) {
            error = std::current_exception();
          }
          const std::lock_guard<std::mutex> guard(lock);
          try {
            if (!error) finish(k, true);
          } catch (...) {
            error = std::current_exception();
          }
          if (error && !failure) failure = error;
          state[k] = State::done;
          changed.notify_all();
        });
      }
    }
    if (std::none_of(state.begin(), state.end(), [](State s) { return s == State::running; })) {
      break;
    }
    changed.wait(held);
  }
  held.unlock();
  for (std::thread& t : threads) t.join();
  // A failure stops new layers from starting; the layers already learning end their runs (each
  // is resumable from its checkpoints) before it is reported.
  if (failure) std::rethrow_exception(failure);
  return {dir.root, summaries};
}

}  // namespace laylearn
