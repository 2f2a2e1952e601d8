#include "runs/learn_config.hpp"

#include <nlohmann/json.hpp>

#include <set>

#include "core/format.hpp"

namespace laylearn {
namespace {

int bounded_int(const ConfigNode& node, std::int64_t lo, std::int64_t hi) {
  const std::int64_t v = node.as_int();
  if (v < lo || v > hi) {
    node.fail("a whole number from " + std::to_string(lo) + " to " + std::to_string(hi));
  }
  return static_cast<int>(v);
}

YAML::Node scalar(const std::string& s) { return YAML::Node(s); }

YAML::Node json_scalar(const nlohmann::json& v) {
  if (v.is_string()) return scalar(v.get<std::string>());
  if (v.is_boolean()) return scalar(v.get<bool>() ? "true" : "false");
  if (v.is_number_integer()) return scalar(std::to_string(v.get<std::int64_t>()));
  if (v.is_number()) return scalar(fmt_num(v.get<double>()));
  return scalar(v.dump());
}

std::string diff(const YAML::Node& a, const YAML::Node& b, const std::string& path) {
  const std::string here = path.empty() ? "(the whole config)" : path;
  if (a.Type() != b.Type()) return here;
  if (a.IsScalar()) return a.Scalar() == b.Scalar() ? "" : here;
  if (a.IsSequence()) {
    if (a.size() != b.size()) return here;
    for (std::size_t i = 0; i < a.size(); ++i) {
      std::string d = diff(a[i], b[i], path + "[" + std::to_string(i) + "]");
      if (!d.empty()) return d;
    }
    return "";
  }
  if (a.IsMap()) {
    std::set<std::string> keys;
    for (const auto& kv : a) keys.insert(kv.first.Scalar());
    for (const auto& kv : b) keys.insert(kv.first.Scalar());
    for (const std::string& k : keys) {
      if (path.empty() && (k == "robots" || k == "backend")) continue;
      const std::string sub = path.empty() ? k : path + "." + k;
      if (!a[k].IsDefined() || !b[k].IsDefined()) return sub;
      std::string d = diff(a[k], b[k], sub);
      if (!d.empty()) return d;
    }
  }
  return "";
}

}  // namespace

void read_layer_settings(const ConfigNode& root, LearnConfig& c) {
  c.task = root.at("task");
  c.task.expect_map();
  c.space = ParameterSpace::from_config(
      space_setting(root, c.dir(), "a key 'space' (a list of dimensions) or 'space_file'"));
  read_learning_settings(root, c);
}

void read_learning_settings(const ConfigNode& root, LearnConfig& c) {
  c.learner = root.at("learner");
  c.learner.expect_map();
  c.trials_per_policy = bounded_int(root.at("trials_per_policy"), 1, 1000000);
  const ConfigNode budget = root.at("budget");
  budget.check_keys({"iterations", "trials"});
  if (auto it = budget.get("iterations")) c.budget.iterations = bounded_int(*it, 1, 1000000000);
  if (auto tr = budget.get("trials")) c.budget.trials = bounded_int(*tr, 1, 2000000000);
  if (!c.budget.iterations && !c.budget.trials) {
    budget.fail("a map with 'iterations', 'trials' or both", "neither");
  }
  c.final_trials = c.trials_per_policy;
  if (auto f = root.get("final_trials")) c.final_trials = bounded_int(*f, 1, 1000000);
}

std::uint64_t read_seed(const ConfigNode& node) {
  const std::int64_t v = node.as_int();
  if (v < 0) node.fail("a whole number >= 0");
  return static_cast<std::uint64_t>(v);
}

int read_robots(const ConfigNode& node) { return bounded_int(node, 1, kMaxRobots); }

LearnConfig read_learn_config(const std::filesystem::path& file) {
  const ConfigNode root = ConfigNode::load_file(file.string());
  root.check_keys({"layer", "seed", "robots", "backend", "task", "space", "space_file", "learner",
                   "trials_per_policy", "budget", "final_trials"});
  LearnConfig c{file, "", 1, 1, {}, root.at("task"), ParameterSpace(), root.at("learner"),
                1,    {}, 1, {}};
  read_layer_settings(root, c);
  const ConfigNode layer = root.has("layer") ? root.at("layer") : c.task.at("name");
  c.layer = layer.as_string();
  // The name becomes a file name (report: plots/<layer>.svg) and a seed label.
  if (!is_plain_folder_name(c.layer)) layer.fail(kFolderNameRule);
  if (auto s = root.get("seed")) c.seed = read_seed(*s);
  if (auto r = root.get("robots")) c.robots = read_robots(*r);
  if (auto b = root.get("backend")) c.backend = read_backend_config(*b);
  return c;
}

YAML::Node space_yaml(const ParameterSpace& space) {
  YAML::Node list(YAML::NodeType::Sequence);
  for (const Dimension& d : space.dimensions()) {
    YAML::Node dim(YAML::NodeType::Map);
    dim["name"] = scalar(d.name);
    dim["unit"] = scalar(d.unit);
    dim["initial"] = scalar(fmt_num(d.initial));
    dim["increment"] = scalar(fmt_num(d.increment));
    dim["lower"] = scalar(fmt_num(d.lower));
    dim["upper"] = scalar(fmt_num(d.upper));
    dim.SetStyle(YAML::EmitterStyle::Flow);
    list.push_back(dim);
  }
  return list;
}

YAML::Node resolved_config(const LearnConfig& c, const nlohmann::json& learner_settings) {
  YAML::Node out(YAML::NodeType::Map);
  out["layer"] = scalar(c.layer);
  out["seed"] = scalar(std::to_string(c.seed));
  out["robots"] = scalar(std::to_string(c.robots));
  out["backend"] = backend_yaml(c.backend);
  out["task"] = YAML::Clone(c.task.yaml());
  out["space"] = space_yaml(c.space);
  YAML::Node learner = YAML::Clone(c.learner.yaml());
  for (const auto& [key, value] : learner_settings.items()) {
    if (!learner[key].IsDefined()) learner[key] = json_scalar(value);
  }
  out["learner"] = learner;
  out["trials_per_policy"] = scalar(std::to_string(c.trials_per_policy));
  YAML::Node budget(YAML::NodeType::Map);
  if (c.budget.iterations) budget["iterations"] = scalar(std::to_string(*c.budget.iterations));
  if (c.budget.trials) budget["trials"] = scalar(std::to_string(*c.budget.trials));
  out["budget"] = budget;
  out["final_trials"] = scalar(std::to_string(c.final_trials));
  return out;
}

std::string to_yaml_text(const YAML::Node& node) {
  YAML::Emitter e;
  e << node;
  return std::string(e.c_str()) + "\n";
}

std::string first_config_difference(const YAML::Node& a, const YAML::Node& b,
                                    const std::vector<std::string>& ignored_task_settings) {
  if (ignored_task_settings.empty()) return diff(a, b, "");
  YAML::Node x = YAML::Clone(a), y = YAML::Clone(b);
  for (YAML::Node* n : {&x, &y}) {
    if (!n->IsMap() || !(*n)["task"].IsMap()) continue;
    YAML::Node task = (*n)["task"];
    for (const std::string& s : ignored_task_settings) task.remove(s);
  }
  return diff(x, y, "");
}

}  // namespace laylearn
