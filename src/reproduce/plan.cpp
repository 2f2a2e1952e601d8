#include "reproduce/plan.hpp"

#include <algorithm>

#include "core/config_node.hpp"
#include "core/errors.hpp"
#include "core/excerpt.hpp"
#include "layered/stack.hpp"
#include "robot/gait_file.hpp"

namespace laylearn {
namespace fs = std::filesystem;
namespace {

int sized(const ConfigNode& node, std::int64_t lo, std::int64_t hi) {
  const std::int64_t v = node.as_int();
  if (v < lo || v > hi) {
    node.fail("a whole number from " + std::to_string(lo) + " to " + std::to_string(hi),
              std::to_string(v));
  }
  return static_cast<int>(v);
}

EvaluationSizes read_sizes(const ConfigNode& node) {
  node.expect_map();
  node.check_keys({"speed_traversals", "curve_trials", "repeats", "repeat_trials", "table_trials",
                   "cross_trials", "trace_trials"});
  EvaluationSizes s;
  s.speed_traversals = sized(node.at("speed_traversals"), 1, 100000);
  s.curve_trials = sized(node.at("curve_trials"), 1, 100000);
  s.repeats = sized(node.at("repeats"), 1, 100);
  s.repeat_trials = sized(node.at("repeat_trials"), 1, 100000);
  s.table_trials = sized(node.at("table_trials"), 1, 100000);
  s.cross_trials = sized(node.at("cross_trials"), 1, 100000);
  s.trace_trials = sized(node.at("trace_trials"), 0, 1000);
  return s;
}

// The stack file must be the paper's two layers; which is which is read from the names.
void check_paper_stack(const Experiment& e) {
  const std::string file = e.file.string();
  const std::string expected =
      "two layers: 'gait' (task gait_traversal) and 'acquisition' (task ball_acquisition, "
      "uses: [gait])";
  if (e.layers.size() != 2) {
    throw InputError(file, "layers", expected, std::to_string(e.layers.size()) + " layers");
  }
  const Layer& gait = e.layers[0];
  const Layer& acq = e.layers[1];
  if (gait.name != "gait" || acq.name != "acquisition") {
    throw InputError(file, "layers", expected,
                     "layers named '" + gait.name + "' and '" + acq.name + "'");
  }
  if (gait.config.task.at("name").as_string() != "gait_traversal") {
    throw InputError(file, "layers[gait].task.name", "gait_traversal",
                     quote_input(gait.config.task.at("name").as_string()));
  }
  if (acq.config.task.at("name").as_string() != "ball_acquisition") {
    throw InputError(file, "layers[acquisition].task.name", "ball_acquisition",
                     quote_input(acq.config.task.at("name").as_string()));
  }
  if (acq.uses.size() != 1 || acq.uses[0].layer != "gait" || acq.uses[0].setting != "gait") {
    throw InputError(file, "layers[acquisition].uses", "[gait] (the learned gait as `gait:`)",
                     acq.uses.empty() ? "no uses" : "another use");
  }
  // The reproduction measures the paper's sequential layers; an overlapping stack is run and
  // reported by `laylearn run`.
  if (!gait.reopen.empty() || !acq.reopen.empty()) {
    throw InputError(file, "layers[acquisition].reopen",
                     "no reopen: (the paper's layers are sequential; run an overlapping stack with "
                     "laylearn run)",
                     "a layer that re-opens lower parameters");
  }
}

}  // namespace

std::string gait_layer_name(const std::string& gait) { return "gait_" + gait; }
std::string acquisition_layer_name(const std::string& gait) { return "acquisition_" + gait; }

fs::path full_plan_path() { return fs::path(configs_dir()) / "reproduce.yaml"; }
fs::path quick_plan_path() { return fs::path(configs_dir()) / "reproduce-quick.yaml"; }

ReproducePlan read_reproduce_plan(const fs::path& file, std::optional<std::uint64_t> seed,
                                  std::optional<int> robots) {
  const ConfigNode root = ConfigNode::load_file(file.string());
  root.expect_map();
  root.check_keys({"stack", "gaits", "evaluations"});
  ReproducePlan plan;
  plan.file = file;
  if (const auto g = root.get("gaits")) {
    std::vector<std::string> names;
    for (const ConfigNode& item : g->items()) names.push_back(item.as_string());
    // The paper's gaits in order, from A: [A], [A, B] or [A, B, C].
    const bool prefix = !names.empty() && names.size() <= kReproduceGaits.size() &&
                        std::equal(names.begin(), names.end(), kReproduceGaits.begin());
    if (!prefix) g->fail("[A], [A, B] or [A, B, C]");
    plan.gaits = names;
  }
  plan.sizes = read_sizes(root.at("evaluations"));
  const ConfigNode stack_node = root.at("stack");
  plan.stack = stack_node.as_existing_file(file.parent_path(),
                                           "an experiment file (relative to the plan's folder)");
  // Each gait's pair is read from the file anew, so the six layers share no YAML tree (Layer
  // copies share their nodes; with_inputs hands each layer's task a copy of its own). The three
  // gait layers come
  // first, then the three acquisition layers: any bottom-up order gives the same results (a
  // layer's seed comes from its name), and this one has every gait, which no ball or
  // perception setting touches, learned before the first acquisition trial.
  std::vector<Layer> acquisitions;
  for (const std::string& g : plan.gaits) {
    Experiment pair = read_experiment(StackRequest{plan.stack, {}, seed, robots, false, {}});
    check_paper_stack(pair);
    plan.experiment.file = pair.file;
    plan.experiment.seed = pair.seed;
    plan.experiment.robots = pair.robots;
    Layer gait = pair.layers[0], acq = pair.layers[1];
    gait.name = gait.config.layer = gait_layer_name(g);
    acq.name = acq.config.layer = acquisition_layer_name(g);
    acq.uses[0].layer = gait.name;
    plan.experiment.layers.push_back(gait);
    acquisitions.push_back(acq);
  }
  for (const Layer& acq : acquisitions) plan.experiment.layers.push_back(acq);
  return plan;
}

nlohmann::ordered_json ReproducePlan::to_json() const {
  nlohmann::ordered_json j;
  j["seed"] = experiment.seed;
  j["gaits"] = gaits;
  j["evaluations"] = {{"speed_traversals", sizes.speed_traversals},
                      {"curve_trials", sizes.curve_trials},
                      {"repeats", sizes.repeats},
                      {"repeat_trials", sizes.repeat_trials},
                      {"table_trials", sizes.table_trials},
                      {"cross_trials", sizes.cross_trials},
                      {"trace_trials", sizes.trace_trials}};
  return j;
}

}  // namespace laylearn
