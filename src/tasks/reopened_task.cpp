#include "tasks/reopened_task.hpp"

#include <map>
#include <mutex>
#include <optional>
#include <set>
#include <utility>

#include "core/format.hpp"
#include "core/policy_file.hpp"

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

class ReopenedWorker final : public Worker {
 public:
  ReopenedWorker(InnerRecipe recipe, const std::vector<ReopenedParameter>& reopened,
                 const std::vector<std::size_t>& own_index, const Policy& held)
      : recipe_(std::move(recipe)), reopened_(reopened), own_index_(own_index), held_(held) {}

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
    if (held_.size() > 0) return worker_->evaluate(held_, trials, seed, on_trial);
    Policy own(static_cast<Eigen::Index>(own_index_.size()));
    for (std::size_t i = 0; i < own_index_.size(); ++i) {
      own[static_cast<Eigen::Index>(i)] = policy[static_cast<Eigen::Index>(own_index_[i])];
    }
    return worker_->evaluate(own, trials, seed, on_trial);
  }

 private:
  InnerRecipe recipe_;
  std::vector<ReopenedParameter> reopened_;
  std::vector<std::size_t> own_index_;
  Policy held_;  // with `hold:`, the task's own parameters, the same in every trial
  std::vector<double> values_;
  std::unique_ptr<Task> task_;
  std::unique_ptr<Worker> worker_;
};

class ReopenedTask final : public Task {
 public:
  ReopenedTask(InnerRecipe recipe, ParameterSpace space, std::vector<ReopenedParameter> reopened,
               std::vector<std::size_t> own_index, Policy held, std::unique_ptr<Task> prototype)
      : recipe_(std::move(recipe)),
        space_(std::move(space)),
        reopened_(std::move(reopened)),
        own_index_(std::move(own_index)),
        held_(std::move(held)),
        prototype_(std::move(prototype)) {}

  std::string name() const override { return prototype_->name(); }
  const ParameterSpace& space() const override { return space_; }
  std::string score_unit() const override { return prototype_->score_unit(); }
  std::unique_ptr<Worker> make_worker() const override {
    const std::lock_guard<std::mutex> guard(copy_lock_);
    return std::make_unique<ReopenedWorker>(recipe_.copy(), reopened_, own_index_, held_);
  }
  double aggregate(std::span<const TrialOutcome> trials) const override {
    return prototype_->aggregate(trials);
  }
  std::optional<ValueRange> trial_value_range() const override {
    return prototype_->trial_value_range();
  }

 private:
  InnerRecipe recipe_;
  ParameterSpace space_;
  std::vector<ReopenedParameter> reopened_;
  std::vector<std::size_t> own_index_;
  Policy held_;
  std::unique_ptr<Task> prototype_;  // the inner task at the space's initial policy
  mutable std::mutex copy_lock_;     // make_worker may be called from several threads
};

// `hold: FILE` (or the policy inline): the task's own parameters held at a learned policy's values
// while the layer learns only re-opened ones (previous learned layer refinement). Each becomes a
// dimension of the inner task's own space pinned at its value (lower = initial = upper), in the
// policy's order.
struct Held {
  ParameterSpace space;
  Policy values;
  std::string file;
};
std::optional<Held> read_held(const ConfigNode& node, const std::filesystem::path& config_dir) {
  const auto hold = node.get("hold");
  if (!hold) return std::nullopt;
  const PolicySetting held = read_policy_setting(*hold, config_dir);
  std::vector<Dimension> dims;
  std::vector<double> values;
  for (const std::string& name : held.policy.keys()) {
    const double v = held.policy.at(name).as_double();
    dims.push_back({name, "", v, 1.0, v, v});
    values.push_back(v);
  }
  if (dims.empty()) hold->fail("a policy {parameter: value, ...} of the task's own parameters");
  return Held{ParameterSpace(std::move(dims)),
              Eigen::Map<const Policy>(values.data(), static_cast<Eigen::Index>(values.size())),
              held.file};
}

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
  std::vector<Dimension> own;
  std::vector<std::size_t> own_index;
  for (std::size_t i = 0; i < space.size(); ++i) {
    if (taken.contains(i)) continue;
    own.push_back(space[i]);
    own_index.push_back(i);
  }
  const std::optional<Held> held = read_held(node, config_dir);
  if (held && !own.empty()) {
    node.at("hold").fail("a space of re-opened parameters only (hold: fixes the task's own)",
                         "a space with '" + own.front().name + "' too");
  }
  if (!held && own.empty()) {
    reopen.fail(
        "at least one parameter of the task's own in the space beside the re-opened ones "
        "(or `hold:` a policy of them, to refine only the re-opened ones)",
        "a space of re-opened parameters only");
  }
  recipe.own = held ? held->space : ParameterSpace(std::move(own));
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
                                        std::move(own_index), held ? held->values : Policy(),
                                        std::move(prototype));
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
  std::vector<Dimension> own;
  std::vector<double> values;
  for (std::size_t i = 0; i < space.size(); ++i) {
    if (taken.contains(i)) continue;
    own.push_back(space[i]);
    values.push_back(joint[static_cast<Eigen::Index>(i)]);
  }
  if (std::optional<Held> held = read_held(node, config_dir)) {
    split.own_space = std::move(held->space);
    split.own = std::move(held->values);
    return split;
  }
  split.own_space = ParameterSpace(std::move(own));
  split.own = Eigen::Map<const Policy>(values.data(), static_cast<Eigen::Index>(values.size()));
  return split;
}

}  // namespace laylearn
