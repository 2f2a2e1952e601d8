#include "compare/comparison_plan.hpp"

#include <algorithm>
#include <memory>
#include <set>

#include "core/errors.hpp"
#include "core/excerpt.hpp"
#include "core/format.hpp"
#include "core/seed.hpp"
#include "eval/backend.hpp"
#include "learn/registry.hpp"
#include "tasks/task_registry.hpp"

namespace laylearn {
namespace {

YAML::Node scalar(const std::string& s) { return YAML::Node(s); }

// The learner nodes of --learners-config: a list of maps like a config's `learner:` node.
std::vector<ConfigNode> read_learners_config(const std::filesystem::path& file) {
  const ConfigNode root = ConfigNode::load_file(file.string());
  if (!root.is_list()) root.fail("a list of learner settings ({name: LEARNER, ...})");
  std::vector<ConfigNode> out;
  std::set<std::string> seen;
  for (const ConfigNode& item : root.items()) {
    item.expect_map();
    const ConfigNode name = item.at("name");
    if (!seen.insert(name.as_string()).second) {
      name.fail("a learner listed once", quote_input(name.as_string()) + " again");
    }
    out.push_back(item);
  }
  return out;
}

ConfigNode default_node(const std::string& name) {
  YAML::Node n(YAML::NodeType::Map);
  n["name"] = scalar(name);
  return ConfigNode(n, std::make_shared<const std::string>("--learners"), "");
}

}  // namespace

std::vector<std::string> split_learner_list(const std::string& text) {
  std::vector<std::string> out;
  std::size_t pos = 0;
  while (true) {
    const std::size_t comma = text.find(',', pos);
    std::string item =
        text.substr(pos, comma == std::string::npos ? std::string::npos : comma - pos);
    const auto first = item.find_first_not_of(" \t");
    const auto last = item.find_last_not_of(" \t");
    item = first == std::string::npos ? "" : item.substr(first, last - first + 1);
    if (item.empty()) {
      throw InputError("", "--learners", "comma-separated learner names, none blank",
                       quote_input(text));
    }
    out.push_back(item);
    if (comma == std::string::npos) return out;
    pos = comma + 1;
  }
}

ComparePlan make_compare_plan(const CompareRequest& r) {
  ComparePlan plan{read_learn_config(r.config), {}, {}, {}, 1, 0, 1};
  const std::string config_file = r.config.string();
  if (r.seeds < 1 || r.seeds > 10000) {
    throw InputError("", "--seeds", "a whole number of seeds from 1 to 10000",
                     std::to_string(r.seeds));
  }
  plan.seeds = r.seeds;
  plan.base.backend = apply_backend_override(plan.base.backend, r.backend);
  if (r.robots) {
    plan.base.robots = robots_override(*r.robots);
  }
  if (r.final_trials) {
    if (*r.final_trials < 1) {
      throw InputError("", "--final-trials", "a whole number >= 1",
                       std::to_string(*r.final_trials));
    }
    plan.base.final_trials = *r.final_trials;
  }
  plan.curve_trials = r.curve_trials.value_or(plan.base.final_trials);
  if (plan.curve_trials < 1) {
    throw InputError("", "--curve-trials", "a whole number >= 1",
                     std::to_string(plan.curve_trials));
  }
  if (r.measure_blocks) {
    if (*r.measure_blocks < 1) {
      throw InputError("", "--measure-blocks", "a whole number >= 1",
                       std::to_string(*r.measure_blocks));
    }
    plan.measure_block_trials = *r.measure_blocks;
  }
  if (r.budget_trials) {
    if (*r.budget_trials < 1) {
      throw InputError("", "--budget-trials", "a whole number >= 1",
                       std::to_string(*r.budget_trials));
    }
    plan.budget_trials = *r.budget_trials;
  } else if (plan.base.budget.trials) {
    plan.budget_trials = *plan.base.budget.trials;
  } else {
    throw InputError(config_file, "budget.trials",
                     "a trial budget for every learner (budget.trials in the config, or "
                     "--budget-trials)",
                     "none (an iteration budget means different trials for different learners)");
  }
  if (r.learners.empty()) throw InputError("", "--learners", "at least one learner", "none");

  std::vector<ConfigNode> from_file;
  if (r.learners_config) from_file = read_learners_config(*r.learners_config);
  const std::vector<std::string> known = learner_names();
  for (const ConfigNode& node : from_file) {
    const std::string name = node.at("name").as_string();
    if (std::find(known.begin(), known.end(), name) == known.end()) {
      node.at("name").fail("one of the learners {" + join(known, ", ") + "}");
    }
  }
  // The task is built once here so that a bad task node stops the comparison before any work.
  make_task(plan.base.task, plan.base.space, plan.base.dir());

  std::set<std::string> seen;
  for (const std::string& name : r.learners) {
    if (!seen.insert(name).second) {
      throw InputError("", "--learners", "each learner once", quote_input(name) + " twice");
    }
    std::optional<ConfigNode> node;
    for (const ConfigNode& n : from_file) {
      if (n.at("name").as_string() == name) node.emplace(n);
    }
    if (!node && plan.base.learner.at("name").as_string() == name) node.emplace(plan.base.learner);
    if (!node) node.emplace(default_node(name));
    const Seed learner_seed = Seed(1).child(plan.base.layer).child("learner");
    const std::unique_ptr<Learner> learner = make_learner(*node, plan.base.space, learner_seed);
    const auto first = static_cast<std::int64_t>(learner->ask().size());
    const std::int64_t needed = first * plan.base.trials_per_policy;
    if (needed > plan.budget_trials) {
      throw InputError("", "--budget-trials",
                       "at least " + std::to_string(needed) + " trials (one iteration of " + name +
                           ": " + std::to_string(first) + " policies x " +
                           std::to_string(plan.base.trials_per_policy) + " trials per policy)",
                       std::to_string(plan.budget_trials));
    }
    plan.learners.push_back(name);
    plan.learner_nodes.push_back(*node);
    plan.learner_settings.push_back(learner->settings());
  }
  return plan;
}

LearnConfig ComparePlan::run_config(std::size_t learner, int seed) const {
  // Built whole: assigning to a copied ConfigNode would write through yaml-cpp's shared node
  // into `base` (YAML::Node assignment changes the node it refers to).
  return LearnConfig{base.file,
                     base.layer,
                     static_cast<std::uint64_t>(seed),
                     base.robots,
                     base.backend,
                     base.task,
                     base.space,
                     learner_nodes.at(learner),
                     base.trials_per_policy,
                     LearnBudget{std::nullopt, budget_trials},
                     base.final_trials,
                     {}};
}

YAML::Node ComparePlan::to_yaml() const {
  YAML::Node out(YAML::NodeType::Map);
  YAML::Node names(YAML::NodeType::Sequence);
  for (const std::string& n : learners) names.push_back(scalar(n));
  out["learners"] = names;
  out["seeds"] = scalar(std::to_string(seeds));
  out["budget_trials"] = scalar(std::to_string(budget_trials));
  out["final_trials"] = scalar(std::to_string(base.final_trials));
  out["curve_trials"] = scalar(std::to_string(curve_trials));
  if (measure_block_trials > 0) {
    out["measure_block_trials"] = scalar(std::to_string(measure_block_trials));
  }
  YAML::Node runs(YAML::NodeType::Map);
  for (std::size_t l = 0; l < learners.size(); ++l) {
    LearnConfig c = run_config(l, 1);
    c.robots = 1;
    runs[learners[l]] = resolved_config(c, learner_settings[l]);
  }
  out["runs"] = runs;
  return out;
}

}  // namespace laylearn
