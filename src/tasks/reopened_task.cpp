#include "tasks/reopened_task.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <mutex>
#include <optional>
#include <set>
#include <utility>

#include "core/format.hpp"
#include "core/policy_file.hpp"
#include "tasks/task_registry.hpp"

namespace laylearn {
namespace {

// What a worker needs to build the inner task for any values of the re-opened parameters: its
// own deep copies of the nodes (a worker's thread never reads YAML another thread reads).
struct InnerRecipe {
  TaskFactory factory;
  ConfigNode node;                             // the inner task's node, without `reopen:`
  std::map<std::string, ConfigNode> lowers;    // setting -> the lower policy {parameter: value}
  ParameterSpace own;
  std::filesystem::path dir;

  InnerRecipe copy() const {
    InnerRecipe r{factory, node.clone(), {}, own, dir};
    for (const auto& [setting, policy] : lowers) r.lowers.emplace(setting, policy.clone());
    return r;
  }

  // The inner task handed the lower policies with the re-opened parameters at `values`
  // (one per entry of `reopened`, in that order).
  std::unique_ptr<Task> build(const std::vector<ReopenedParameter>& reopened,
                              const std::vector<double>& values) const {
    YAML::Node n = YAML::Clone(node.yaml());
    std::map<std::string, YAML::Node> maps;
    for (const auto& [setting, policy] : lowers) maps[setting] = YAML::Clone(policy.yaml());
    for (std::size_t i = 0; i < reopened.size(); ++i) {
      maps[reopened[i].setting][reopened[i].parameter] = fmt_num(values[i]);
    }
    for (auto& [setting, map] : maps) n[setting] = map;
    return factory(ConfigNode(n, std::make_shared<const std::string>(node.file()), node.path()),
                   own, dir);
  }
};

// How a joint policy gives the inner task its own policy. Without `hold:` the task's own
// parameters are the space's dimensions that are not re-opened, in the space's order. With
// `hold: POLICY` (a file or the policy inline) they are the held policy's, in its order, each at
// its held value (a dimension pinned there, lower = initial = upper) except those the space also
// has, which are learned: previous learned layer refinement when the space has none of them, the
// seam of two independently learned layers when it has some.
struct OwnLayout {
  ParameterSpace space;  // the inner task's own space
  Policy base;           // its policy before the learned values are put in
  std::vector<std::pair<Eigen::Index, Eigen::Index>> slots;  // (own position, joint index)
  bool held = false;

  Policy own(const Policy& joint) const {
    Policy p = base;
    for (const auto& [at, from] : slots) p[at] = joint[from];
    return p;
  }
};

OwnLayout own_layout(const ConfigNode& node, const ParameterSpace& space,
                     const std::set<std::size_t>& reopened, const std::filesystem::path& dir) {
  std::vector<std::size_t> learned;
  for (std::size_t i = 0; i < space.size(); ++i) {
    if (!reopened.contains(i)) learned.push_back(i);
  }
  OwnLayout layout;
  const auto hold = node.get("hold");
  if (!hold) {
    if (learned.empty()) {
      node.at("reopen").fail(
          "at least one parameter of the task's own in the space beside the re-opened ones "
          "(or `hold:` a policy of them, to learn only the re-opened ones)",
          "a space of re-opened parameters only");
    }
    std::vector<Dimension> dims;
    for (std::size_t k = 0; k < learned.size(); ++k) {
      dims.push_back(space[learned[k]]);
      layout.slots.emplace_back(static_cast<Eigen::Index>(k),
                                static_cast<Eigen::Index>(learned[k]));
    }
    layout.space = ParameterSpace(std::move(dims));
    layout.base = Policy::Zero(static_cast<Eigen::Index>(learned.size()));
    return layout;
  }
  const PolicySetting held = read_policy_setting(*hold, dir);
  const std::vector<std::string> keys = held.policy.keys();
  if (keys.empty()) hold->fail("a policy {parameter: value, ...} of the task's own parameters");
  for (std::size_t i : learned) {
    if (std::find(keys.begin(), keys.end(), space[i].name) == keys.end()) {
      hold->fail("a held policy with every own parameter the space learns: one of {" +
                     join(keys, ", ") + "} (" + (held.file.empty() ? "inline" : held.file) + ")",
                 "a space with '" + space[i].name + "'");
    }
  }
  std::vector<Dimension> dims;
  std::vector<double> values;
  for (std::size_t k = 0; k < keys.size(); ++k) {
    const double v = held.policy.at(keys[k]).as_double();
    const auto in_space = space.index_of(keys[k]);
    if (in_space && !reopened.contains(*in_space)) {
      dims.push_back(space[*in_space]);
      layout.slots.emplace_back(static_cast<Eigen::Index>(k), static_cast<Eigen::Index>(*in_space));
    } else {
      dims.push_back({keys[k], "", v, 1.0, v, v});
    }
    values.push_back(v);
  }
  layout.space = ParameterSpace(std::move(dims));
  layout.base = Eigen::Map<const Policy>(values.data(), static_cast<Eigen::Index>(values.size()));
  layout.held = true;
  return layout;
}

// `concurrent: {SETTING: {task: TASK, space: SPACE, every: N, weight: W}}`: each candidate's
// re-opened lower policy (in the lower layer's space SPACE, a list of dimensions) is also scored
// in the lower layer's own task (concurrent layered learning): one trial of
// TASK for every N trials of the layer's task, attached to trials 0, N, 2N, ... of the
// evaluation (their `detail.concurrent.SETTING`, their robot time added to theirs), and the
// score is the task's own plus W times TASK's score of those trials.
struct LowerScore {
  std::string setting;
  std::shared_ptr<const Task> task;  // the lower layer's own task, on `space`
  int every = 1;
  double weight = 0;
  Policy base;                                               // the lower policy, in its order
  std::vector<std::pair<Eigen::Index, Eigen::Index>> slots;  // (its position, joint index)

  Policy lower_policy(const Policy& joint) const {
    Policy p = base;
    for (const auto& [at, from] : slots) p[at] = joint[from];
    return p;
  }
  std::vector<TrialOutcome> attached(std::span<const TrialOutcome> trials) const {
    std::vector<TrialOutcome> out;
    for (const TrialOutcome& t : trials) {
      const auto c = t.detail.find("concurrent");
      if (c == t.detail.end() || !c->contains(setting)) continue;
      out.push_back(TrialOutcome::from_json(c->at(setting)));
    }
    return out;
  }
};

std::vector<LowerScore> read_lower_scores(const ConfigNode& node,
                                          const std::vector<ReopenedParameter>& reopened,
                                          const InnerRecipe& recipe,
                                          const std::filesystem::path& dir) {
  std::vector<LowerScore> scores;
  const auto concurrent = node.get("concurrent");
  if (!concurrent) return scores;
  if (!concurrent->is_map() || concurrent->keys().empty()) {
    concurrent->fail(
        "a map {setting: {task: TASK, space: SPACE, every: N, weight: W}} naming re-opened "
        "settings");
  }
  for (const std::string& setting : concurrent->keys()) {
    const ConfigNode entry = concurrent->at(setting);
    const auto lower = recipe.lowers.find(setting);
    if (lower == recipe.lowers.end()) {
      entry.fail("a setting whose parameters `reopen:` re-opens", "'" + setting + "'");
    }
    entry.expect_map();
    entry.check_keys({"task", "space", "space_file", "every", "weight"});
    LowerScore l;
    l.setting = setting;
    const std::int64_t every = entry.at("every").as_int();
    if (every < 1 || every > 1000000) entry.at("every").fail("a whole number from 1 to 1000000");
    l.every = static_cast<int>(every);
    l.weight = entry.at("weight").as_double();
    if (!std::isfinite(l.weight) || l.weight < 0) entry.at("weight").fail("a number >= 0");
    // The lower task on the lower layer's space; a candidate's lower policy is the lower policy
    // the task is handed, in that space's order, with the re-opened parameters at its values.
    // `space:` inline, or `space_file:` (relative to the config), as a learn config gives its own.
    const ConfigNode space_node = space_setting(
        entry, dir, "one of space (a list of dimensions) or space_file: the lower layer's space");
    ParameterSpace lower_space = ParameterSpace::from_config(space_node);
    std::vector<double> values;
    for (std::size_t k = 0; k < lower_space.size(); ++k) {
      const std::string& name = lower_space[k].name;
      if (!lower->second.has(name)) {
        space_node.fail("the space of the lower policy in task." + setting + " {" +
                                   join(lower->second.keys(), ", ") + "}",
                               "a space with '" + name + "'");
      }
      values.push_back(lower->second.at(name).as_double());
      for (const ReopenedParameter& r : reopened) {
        if (r.setting == setting && r.parameter == name) {
          l.slots.emplace_back(static_cast<Eigen::Index>(k), static_cast<Eigen::Index>(r.index));
        }
      }
    }
    l.base = Eigen::Map<const Policy>(values.data(), static_cast<Eigen::Index>(values.size()));
    l.task = make_task(entry.at("task"), lower_space, dir);
    scores.push_back(std::move(l));
  }
  return scores;
}

class ReopenedWorker final : public Worker {
 public:
  ReopenedWorker(InnerRecipe recipe, const std::vector<ReopenedParameter>& reopened,
                 const OwnLayout& own, const std::vector<LowerScore>& scores,
                 std::vector<std::unique_ptr<Worker>> lower_workers)
      : recipe_(std::move(recipe)),
        reopened_(reopened),
        own_(own),
        scores_(scores),
        lower_workers_(std::move(lower_workers)) {}

  std::vector<TrialOutcome> evaluate(const Policy& policy, int trials, const Seed& seed,
                                     const TrialCallback& on_trial) override {
    std::vector<double> values;
    for (const ReopenedParameter& r : reopened_) {
      values.push_back(policy[static_cast<Eigen::Index>(r.index)]);
    }
    // A task (and its robot) per lower policy: the inner worker is a pure function of its
    // task, policy, trials and seed, so one built for other values is never reused.
    if (!worker_ || values != values_) {
      worker_.reset();
      task_ = recipe_.build(reopened_, values);
      worker_ = task_->make_worker();
      values_ = values;
    }
    if (scores_.empty()) return worker_->evaluate(own_.own(policy), trials, seed, on_trial);
    // The lower layer's own trials first, each from its own seed, so every trial of the layer's
    // task carries its attachment when it is reported.
    std::vector<std::vector<TrialOutcome>> lower(scores_.size());
    for (std::size_t c = 0; c < scores_.size(); ++c) {
      const LowerScore& l = scores_[c];
      lower[c] =
          lower_workers_[c]->evaluate(l.lower_policy(policy), (trials + l.every - 1) / l.every,
                                      seed.child("concurrent").child(l.setting), nullptr);
    }
    const auto attach = [&](int k, TrialOutcome o) {
      for (std::size_t c = 0; c < scores_.size(); ++c) {
        const LowerScore& l = scores_[c];
        if (k % l.every != 0) continue;
        const TrialOutcome& t = lower[c].at(static_cast<std::size_t>(k / l.every));
        o.detail["concurrent"][l.setting] = t.to_json();
        o.robot_seconds += t.robot_seconds;
      }
      return o;
    };
    TrialCallback reported;
    if (on_trial) reported = [&](int k, const TrialOutcome& o) { on_trial(k, attach(k, o)); };
    std::vector<TrialOutcome> out = worker_->evaluate(own_.own(policy), trials, seed, reported);
    for (std::size_t k = 0; k < out.size(); ++k) out[k] = attach(static_cast<int>(k), out[k]);
    return out;
  }

 private:
  InnerRecipe recipe_;
  std::vector<ReopenedParameter> reopened_;
  OwnLayout own_;
  std::vector<LowerScore> scores_;
  std::vector<std::unique_ptr<Worker>> lower_workers_;
  std::vector<double> values_;
  std::unique_ptr<Task> task_;
  std::unique_ptr<Worker> worker_;
};

class ReopenedTask final : public Task {
 public:
  ReopenedTask(InnerRecipe recipe, ParameterSpace space, std::vector<ReopenedParameter> reopened,
               OwnLayout own, std::vector<LowerScore> scores, std::unique_ptr<Task> prototype)
      : recipe_(std::move(recipe)),
        space_(std::move(space)),
        reopened_(std::move(reopened)),
        own_(std::move(own)),
        scores_(std::move(scores)),
        prototype_(std::move(prototype)) {}

  std::string name() const override { return prototype_->name(); }
  const ParameterSpace& space() const override { return space_; }
  std::string score_unit() const override {
    std::string unit = prototype_->score_unit();
    for (const LowerScore& l : scores_) {
      unit += " + " + fmt_num(l.weight) + " x " + l.task->score_unit() + " (" + l.setting + ")";
    }
    return unit;
  }
  std::unique_ptr<Worker> make_worker() const override {
    const std::lock_guard<std::mutex> guard(copy_lock_);
    std::vector<std::unique_ptr<Worker>> lower;
    for (const LowerScore& l : scores_) lower.push_back(l.task->make_worker());
    return std::make_unique<ReopenedWorker>(recipe_.copy(), reopened_, own_, scores_,
                                            std::move(lower));
  }
  double aggregate(std::span<const TrialOutcome> trials) const override {
    double score = prototype_->aggregate(trials);
    for (const LowerScore& l : scores_) {
      const std::vector<TrialOutcome> lower = l.attached(trials);
      if (!lower.empty()) score += l.weight * l.task->aggregate(lower);
    }
    return score;
  }
  std::optional<ValueRange> trial_value_range() const override {
    return prototype_->trial_value_range();
  }
  // The task's own summary with this score and unit, and each concurrent lower task's summary
  // of the lower trials attached to these.
  nlohmann::ordered_json summarise(std::span<const TrialOutcome> trials) const override {
    nlohmann::ordered_json j = prototype_->summarise(trials);
    j["score"] = aggregate(trials);
    j["score_unit"] = score_unit();
    for (const LowerScore& l : scores_)
      j["concurrent"][l.setting] = l.task->summarise(l.attached(trials));
    return j;
  }

 private:
  InnerRecipe recipe_;
  ParameterSpace space_;
  std::vector<ReopenedParameter> reopened_;
  OwnLayout own_;
  std::vector<LowerScore> scores_;
  std::unique_ptr<Task> prototype_;  // the inner task at the space's initial policy
  mutable std::mutex copy_lock_;     // make_worker may be called from several threads
};

}  // namespace

std::string reopened_dimension(const std::string& setting, const std::string& parameter) {
  return setting + "." + parameter;
}

std::unique_ptr<Task> make_reopened_task(const ConfigNode& node, const ParameterSpace& space,
                                         const std::filesystem::path& config_dir,
                                         const std::vector<std::string>& input_settings,
                                         const TaskFactory& inner) {
  const std::string task = node.at("name").as_string();
  const ConfigNode reopen = node.at("reopen");
  if (!reopen.is_map() || reopen.keys().empty()) {
    reopen.fail("a map {setting: [parameter, ...]} naming lower-layer results the task is handed");
  }
  InnerRecipe recipe{inner, node.clone(), {}, ParameterSpace(), config_dir};
  YAML::Node inner_yaml = recipe.node.yaml();
  inner_yaml.remove("reopen");
  std::vector<ReopenedParameter> reopened;
  std::set<std::size_t> taken;
  for (const std::string& setting : reopen.keys()) {
    const ConfigNode list = reopen.at(setting);
    bool input = false;
    for (const std::string& s : input_settings) input = input || s == setting;
    if (!input) {
      list.fail("a setting through which task '" + task + "' takes a lower-layer result: one of {" +
                    join(input_settings, ", ") + "}",
                "'" + setting + "'");
    }
    if (!node.has(setting)) {
      list.fail("a lower-layer result in task." + setting + " whose parameters it re-opens",
                "no task." + setting);
    }
    const PolicySetting lower = read_policy_setting(node.at(setting), config_dir);
    recipe.lowers.emplace(setting, lower.policy.clone());
    if (!list.is_list() || list.items().empty()) {
      list.fail("a list of one or more parameters of the lower policy in task." + setting);
    }
    for (const ConfigNode& item : list.items()) {
      const std::string parameter = item.as_string();
      if (!lower.policy.has(parameter)) {
        item.fail("a parameter of the lower policy {" + join(lower.policy.keys(), ", ") + "} (" +
                      (lower.file.empty() ? "inline" : "in " + lower.file) + ")",
                  "'" + parameter + "'");
      }
      const std::string dimension = reopened_dimension(setting, parameter);
      const auto index = space.index_of(dimension);
      if (!index) {
        item.fail("a dimension '" + dimension +
                      "' in the space (the re-opened parameter's place in this layer's policy)",
                  "a space without it {" + join(space.names(), ", ") + "}");
      }
      if (!taken.insert(*index).second) {
        item.fail("each parameter re-opened once", "'" + parameter + "' again");
      }
      reopened.push_back({setting, parameter, *index});
    }
  }
  OwnLayout own = own_layout(node, space, taken, config_dir);
  recipe.own = own.space;
  std::vector<LowerScore> scores = read_lower_scores(node, reopened, recipe, config_dir);
  inner_yaml.remove("concurrent");
  inner_yaml.remove("hold");
  // Built at the initial policy and at both corners of the re-opened bounds: a lower policy the
  // inner task refuses is refused here, not in a trial.
  const auto at = [&](auto pick) {
    std::vector<double> values;
    for (const ReopenedParameter& r : reopened) values.push_back(pick(space[r.index]));
    return recipe.build(reopened, values);
  };
  at([](const Dimension& d) { return d.lower; });
  at([](const Dimension& d) { return d.upper; });
  std::unique_ptr<Task> prototype = at([](const Dimension& d) { return d.initial; });
  return std::make_unique<ReopenedTask>(std::move(recipe), space, std::move(reopened),
                                        std::move(own), std::move(scores), std::move(prototype));
}

ReopenedSplit split_reopened_policy(const ConfigNode& node, const ParameterSpace& space,
                                    const Policy& joint, const std::filesystem::path& config_dir) {
  ReopenedSplit split;
  std::set<std::size_t> taken;
  const ConfigNode reopen = node.at("reopen");
  for (const std::string& setting : reopen.keys()) {
    const PolicySetting lower = read_policy_setting(node.at(setting), config_dir);
    ReopenedSplit::Lower part{setting, lower.file, {}};
    for (const std::string& name : lower.policy.keys()) {
      part.policy.emplace_back(name, lower.policy.at(name).as_double());
    }
    for (const ConfigNode& item : reopen.at(setting).items()) {
      const std::string parameter = item.as_string();
      const auto index = space.index_of(reopened_dimension(setting, parameter));
      if (!index) throw std::logic_error("split_reopened_policy: no " + parameter);
      taken.insert(*index);
      for (auto& [name, value] : part.policy) {
        if (name == parameter) value = joint[static_cast<Eigen::Index>(*index)];
      }
    }
    split.lowers.push_back(std::move(part));
  }
  const OwnLayout own = own_layout(node, space, taken, config_dir);
  split.own_space = own.space;
  split.own = own.own(joint);
  return split;
}

}  // namespace laylearn
