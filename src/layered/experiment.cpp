#include "layered/experiment.hpp"

#include <unistd.h>

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <map>
#include <set>
#include <system_error>

#include "core/config_node.hpp"
#include "core/errors.hpp"
#include "core/excerpt.hpp"
#include "core/format.hpp"
#include "core/policy_file.hpp"
#include "core/seed.hpp"
#include "learn/registry.hpp"
#include "tasks/reopened_task.hpp"
#include "tasks/task_registry.hpp"

namespace laylearn {
namespace fs = std::filesystem;
namespace {

const std::vector<std::string> kLayerKeys = {"name",
                                             "uses",
                                             "reopen",
                                             "refine",
                                             "seam",
                                             "concurrent",
                                             "task",
                                             "space",
                                             "space_file",
                                             "learner",
                                             "trials_per_policy",
                                             "budget",
                                             "final_trials"};

// A refine layer's task and space come from the layers it names: it gives only how to learn.
const std::vector<std::string> kRefineLayerKeys = {
    "name", "refine", "seam", "learner", "trials_per_policy", "budget", "final_trials"};

std::string setting_names(const std::vector<TaskInput>& inputs) {
  std::vector<std::string> names;
  for (const TaskInput& in : inputs) names.push_back(in.setting);
  return join(names, ", ");
}

// One entry of `uses:`: a layer name, or {layer: NAME, as: SETTING}.
LayerUse read_use(const ConfigNode& item, const std::string& task,
                  const std::vector<TaskInput>& inputs) {
  LayerUse use;
  std::optional<ConfigNode> as;
  if (item.is_map()) {
    item.check_keys({"layer", "as"});
    use.layer = item.at("layer").as_string();
    as = item.get("as");
  } else {
    use.layer = item.as_string();
  }
  if (inputs.empty()) {
    item.fail("no use: task '" + task + "' takes no lower-layer results",
              "a use of layer '" + use.layer + "'");
  }
  if (as) {
    use.setting = as->as_string();
    for (const TaskInput& in : inputs) {
      if (in.setting == use.setting) return use;
    }
    as->fail("a setting through which task '" + task + "' takes a lower-layer result: one of {" +
             setting_names(inputs) + "}");
  }
  for (const TaskInput& in : inputs) {
    if (in.setting == use.layer) use.setting = in.setting;
  }
  if (use.setting.empty() && inputs.size() == 1) use.setting = inputs[0].setting;
  if (use.setting.empty()) {
    item.fail("{layer: " + use.layer + ", as: SETTING} with SETTING one of {" +
                  setting_names(inputs) + "} (task '" + task + "' takes several results)",
              "a bare layer name");
  }
  return use;
}

// NAME or {name, increment, lower, upper}: a parameter of layer `from`'s space, with its unit,
// increment and bounds unless given (given bounds inside the layer's, an increment above 0).
Dimension read_named_dimension(const ConfigNode& p, const Layer& from) {
  if (p.is_map()) p.check_keys({"name", "increment", "lower", "upper"});
  // Never assign one ConfigNode to another: a yaml-cpp node's assignment writes into the tree.
  const std::optional<ConfigNode> name_node = p.is_map() ? p.at("name") : p;
  const std::string name = name_node->as_string();
  const auto index = from.config.space.index_of(name);
  if (!index) {
    name_node->fail(
        "a parameter of layer '" + from.name + "' {" + join(from.config.space.names(), ", ") + "}",
        quote_input(name));
  }
  Dimension d = from.config.space[*index];
  if (p.is_map()) {
    d.increment = p.get_double("increment", d.increment);
    d.lower = p.get_double("lower", d.lower);
    d.upper = p.get_double("upper", d.upper);
    const Dimension& b = from.config.space[*index];
    if (!(d.increment > 0)) p.at("increment").fail("a number above 0");
    if (!(d.lower >= b.lower && d.upper <= b.upper && d.lower <= d.upper)) {
      p.fail("bounds lower <= upper inside layer '" + from.name + "''s [" + fmt_num(b.lower) +
                 ", " + fmt_num(b.upper) + "]",
             "[" + fmt_num(d.lower) + ", " + fmt_num(d.upper) + "]");
    }
  }
  return d;
}

// One entry of `reopen:`: {layer: NAME, parameters: [NAME or {name, increment, lower, upper}]}.
// `taken` holds every lower parameter re-opened so far ("gait.front_body_height" -> the layer
// re-opening it): a lower parameter is re-opened by one layer at most. A refine layer's
// parameters are read by the same rules, with `refining` for its own `taken` and words.
LayerReopen read_reopen(const ConfigNode& item, const Layer& layer, const Layer& lower,
                        std::map<std::string, std::string>& taken, bool refining = false) {
  LayerReopen r;
  r.layer = lower.name;
  for (const LayerUse& u : layer.uses) {
    if (u.layer == lower.name) r.setting = u.setting;
  }
  const ConfigNode list = item.at("parameters");
  if (!list.is_list() || list.items().empty()) {
    list.fail("a list of one or more parameters of layer '" + lower.name + "' {" +
              join(lower.config.space.names(), ", ") + "}");
  }
  for (const ConfigNode& p : list.items()) {
    const Dimension d = read_named_dimension(p, lower);
    const std::string& name = d.name;
    // Never assign one ConfigNode to another: a yaml-cpp node's assignment writes into the tree.
    const std::optional<ConfigNode> name_node = p.is_map() ? p.at("name") : p;
    const std::string key = lower.name + "." + name;
    if (const auto it = taken.find(key); it != taken.end()) {
      name_node->fail(
          refining ? "a parameter no layer refines yet" : "a parameter no layer re-opens yet",
          quote_input(name) + (refining ? ", refined " : ", re-opened ") +
              (it->second == layer.name ? "twice by this layer"
                                        : "by layer '" + it->second + "' too"));
    }
    taken[key] = layer.name;
    const std::string joint = reopened_dimension(r.setting, name);
    if (layer.config.space.index_of(joint)) {
      name_node->fail("a parameter whose place in the joint policy, '" + joint +
                          "', is not a parameter of the layer's own space",
                      "a space that has '" + joint + "'");
    }
    r.parameters.push_back(d);
  }
  return r;
}

// `refine: {layer: LOWER, in: UPPER, parameters: [...]}` of layer i: the layer uses LOWER (through
// the setting UPPER takes it by) and UPPER (to hold its policy), learns in a copy of UPPER's task,
// and re-opens the named parameters of LOWER (read_reopen: the same rules, its own `taken`).
// `seam: {layer: LOWER, in: UPPER, as: SETTING, parameters: [...], own: [...]}` is the same for
// two layers learned apart: LOWER need not be a layer UPPER uses (it is handed to UPPER's task
// through SETTING, by default the one UPPER takes LOWER or its only lower result by), and the
// parameters of UPPER's named in `own` are learned too.
void read_refine(const ConfigNode& item, std::size_t i, std::vector<Layer>& layers,
                 const std::vector<ConfigNode>& nodes,
                 const std::map<std::string, std::size_t>& index,
                 std::map<std::string, std::string>& taken, bool seam) {
  item.expect_map();
  if (seam) {
    item.check_keys({"layer", "in", "as", "parameters", "own"});
  } else {
    item.check_keys({"layer", "in", "parameters"});
  }
  Layer& layer = layers[i];
  const auto find = [&](const ConfigNode& name, const std::string& what) -> std::size_t {
    const std::string n = name.as_string();
    const auto it = index.find(n);
    if (it == index.end()) {
      std::vector<std::string> names;
      for (const Layer& l : layers) names.push_back(l.name);
      name.fail("the name of a layer of this file {" + join(names, ", ") + "}: " + what,
                quote_input(n));
    }
    if (it->second == i) name.fail("another layer: " + what, "the layer itself");
    return it->second;
  };
  const std::size_t up =
      find(item.at("in"), "the layer whose task and learned policy are the context");
  const Layer& upper = layers[up];
  for (const char* form : {"refine", "seam", "reopen", "concurrent"}) {
    if (nodes[up].has(form)) {
      item.at("in").fail(
          "a layer that learns its own parameters only (no refine:, seam:, reopen: or "
          "concurrent:)",
          "layer '" + upper.name + "', which has " + form + ":");
    }
  }
  const ConfigNode lower_name = item.at("layer");
  const std::size_t low = find(lower_name, "the lower layer whose parameters are re-optimised");
  std::string setting;
  for (const LayerUse& u : upper.uses) {
    if (u.layer == layers[low].name) setting = u.setting;
  }
  const std::string task = upper.config.task.at("name").as_string();
  const std::vector<TaskInput>& inputs = task_inputs(task);
  if (seam) {
    if (const auto as = item.get("as")) {
      setting.clear();
      for (const TaskInput& in : inputs) {
        if (in.setting == as->as_string()) setting = in.setting;
      }
      if (setting.empty()) {
        as->fail("a setting through which task '" + task +
                 "' takes a lower-layer result: one of {" + setting_names(inputs) + "}");
      }
    } else if (setting.empty() && inputs.size() == 1) {
      setting = inputs[0].setting;
    } else if (setting.empty()) {
      item.fail("seam.as naming the setting of task '" + task + "' that takes layer '" +
                    layers[low].name + "': one of {" + setting_names(inputs) + "}",
                inputs.empty() ? "a task that takes no lower-layer results" : "no as:");
    }
  } else if (setting.empty()) {
    lower_name.fail("a layer that layer '" + upper.name +
                        "' uses (refinement re-optimises a "
                        "lower layer's parameters in the upper layer's task)",
                    quote_input(layers[low].name));
  }
  layer.refine = LayerRefine{layers[low].name, upper.name, seam};
  layer.config.task = upper.config.task.clone();
  // A seam's lower result replaces whatever the upper task was given there.
  YAML::Node task_yaml = layer.config.task.yaml();
  task_yaml.remove(setting);
  layer.uses = {{layers[low].name, setting}, {upper.name, kHoldSetting}};
  if (const auto own = item.get("own")) {
    if (!own->is_list() || own->items().empty()) {
      own->fail("a list of one or more parameters of layer '" + upper.name + "' {" +
                join(upper.config.space.names(), ", ") + "}");
    }
    std::vector<Dimension> dims;
    for (const ConfigNode& p : own->items()) {
      Dimension d = read_named_dimension(p, upper);
      for (const Dimension& e : dims) {
        if (e.name == d.name) p.fail("each parameter once", quote_input(d.name) + " again");
      }
      dims.push_back(std::move(d));
    }
    layer.config.space = ParameterSpace(std::move(dims));
  }
  layer.reopen.push_back(read_reopen(item, layer, layers[low], taken, true));
}

// `concurrent: {layer: LOWER, parameters: [...], every: N, weight: W, from: learned|initial}`:
// LOWER is a bottom layer this layer uses; its named parameters (all of them by default) are
// re-opened by read_reopen's rules, and its task node is kept to score the candidates in.
void read_concurrent(const ConfigNode& item, Layer& layer, const std::vector<Layer>& layers,
                     const std::map<std::string, std::size_t>& index,
                     std::map<std::string, std::string>& taken) {
  item.expect_map();
  item.check_keys({"layer", "parameters", "every", "weight", "from"});
  const ConfigNode name = item.at("layer");
  std::string setting;
  for (const LayerUse& u : layer.uses) {
    if (u.layer == name.as_string()) setting = u.setting;
  }
  if (setting.empty()) {
    name.fail("a layer this layer uses (it learns that layer's parameters with its own)",
              quote_input(name.as_string()));
  }
  const Layer& lower = layers[index.at(name.as_string())];
  if (!lower.uses.empty() || lower.refine) {
    name.fail("a bottom layer (its own task scores the candidates here, without inputs)",
              "layer '" + lower.name + "', which uses other layers");
  }
  LayerReopen r;
  if (item.has("parameters")) {
    r = read_reopen(item, layer, lower, taken);
  } else {
    r.layer = lower.name;
    r.setting = setting;
    for (const Dimension& d : lower.config.space.dimensions()) {
      const std::string key = lower.name + "." + d.name;
      if (const auto it = taken.find(key); it != taken.end()) {
        name.fail("a layer none of whose parameters another layer re-opens",
                  "'" + d.name + "', re-opened by layer '" + it->second + "' too");
      }
      if (layer.config.space.index_of(reopened_dimension(setting, d.name))) {
        name.fail("a layer whose parameters' places in the joint policy are not the layer's own",
                  "a space that has '" + reopened_dimension(setting, d.name) + "'");
      }
      taken[key] = layer.name;
      r.parameters.push_back(d);
    }
  }
  LayerConcurrent c{1, 0, false, lower.config.task.clone(), lower.config.space};
  const std::int64_t every = item.at("every").as_int();
  if (every < 1 || every > 1000000) item.at("every").fail("a whole number from 1 to 1000000");
  c.every = static_cast<int>(every);
  c.weight = item.at("weight").as_double();
  if (!std::isfinite(c.weight) || c.weight < 0) item.at("weight").fail("a number >= 0");
  if (const auto from = item.get("from")) {
    const std::string f = from->as_string();
    if (f != "learned" && f != "initial") from->fail("learned or initial", quote_input(f));
    c.from_initial = f == "initial";
  }
  layer.concurrent = std::move(c);
  layer.reopen.push_back(std::move(r));
}

// Kahn's algorithm taking the earliest-listed ready layer first; what is left is on a cycle.
std::vector<std::size_t> training_order(const std::vector<Layer>& layers,
                                        const std::vector<ConfigNode>& nodes) {
  std::map<std::string, std::size_t> index;
  for (std::size_t i = 0; i < layers.size(); ++i) index[layers[i].name] = i;
  std::vector<std::size_t> order;
  std::vector<bool> done(layers.size(), false);
  while (order.size() < layers.size()) {
    bool progressed = false;
    for (std::size_t i = 0; i < layers.size() && !progressed; ++i) {
      if (done[i]) continue;
      bool ready = true;
      for (const LayerUse& u : layers[i].uses) ready = ready && done[index.at(u.layer)];
      if (ready) {
        done[i] = progressed = true;
        order.push_back(i);
      }
    }
    if (progressed) continue;
    // Walk the uses from a remaining layer until a layer repeats: that loop is the cycle.
    std::size_t at = 0;
    while (done[at]) ++at;
    std::vector<std::size_t> path;
    std::set<std::size_t> seen;
    while (!seen.contains(at)) {
      seen.insert(at);
      path.push_back(at);
      for (const LayerUse& u : layers[at].uses) {
        if (!done[index.at(u.layer)]) {
          at = index.at(u.layer);
          break;
        }
      }
    }
    std::vector<std::string> cycle;
    bool in = false;
    for (std::size_t p : path) {
      in = in || p == at;
      if (in) cycle.push_back(layers[p].name);
    }
    cycle.push_back(layers[at].name);
    nodes[at].at("uses").fail(
        "layers that do not depend on this one (a stack is trained bottom-up)",
        "a cycle: " + join(cycle, " uses "));
  }
  return order;
}

// Stand-in lower results live in a fresh temporary folder for the length of the check, made by
// mkdtemp: a new folder with an unpredictable name that only this user can enter (never one
// someone else made or could make in between).
class TempFolder {
 public:
  TempFolder() {
    std::string pattern = (fs::temp_directory_path() / "laylearn-check-XXXXXX").string();
    if (::mkdtemp(pattern.data()) == nullptr) {
      throw std::system_error(errno, std::generic_category(),
                              "cannot make a temporary folder " + pattern);
    }
    path_ = pattern;
  }
  ~TempFolder() {
    std::error_code ec;
    fs::remove_all(path_, ec);
  }
  TempFolder(const TempFolder&) = delete;
  TempFolder& operator=(const TempFolder&) = delete;
  const fs::path& path() const { return path_; }

 private:
  fs::path path_;
};

// Called while handling `err`, thrown by building `layer`'s task on the stand-in results: a
// complaint about a stand-in is about the lower layer's result the task is handed, so it is
// rethrown naming the layer in the experiment file and what it uses, not the temporary file.
// Any other complaint is rethrown as it is.
[[noreturn]] void blame_lower_layer(const InputError& err, const Layer& layer,
                                    const fs::path& stand_ins) {
  const fs::path file = err.file();
  if (file.empty() || file.parent_path() != stand_ins) throw;
  const std::string lower = file.stem().string();
  std::string setting;
  for (const LayerUse& u : layer.uses) {
    if (u.layer == lower) setting = u.setting;
  }
  const ConfigNode& task = layer.config.task;
  throw InputError(input_place(task.file(), task.line()) + ": layer '" + layer.name + "' (task " +
                   task.at("name").as_string() + ") cannot take the result of layer '" + lower +
                   "' as its '" + setting + "' (checked before any learning, on layer '" + lower +
                   "''s initial policy): " + err.complaint());
}

// Re-opened or refined parameters as the resolved experiment lists them.
YAML::Node parameters_yaml(const std::vector<Dimension>& dims) {
  YAML::Node parameters(YAML::NodeType::Sequence);
  for (const Dimension& d : dims) {
    YAML::Node p(YAML::NodeType::Map);
    p["name"] = d.name;
    p["increment"] = fmt_num(d.increment);
    p["lower"] = fmt_num(d.lower);
    p["upper"] = fmt_num(d.upper);
    p.SetStyle(YAML::EmitterStyle::Flow);
    parameters.push_back(p);
  }
  return parameters;
}

}  // namespace

Experiment read_experiment(const fs::path& file) {
  const ConfigNode root = ConfigNode::load_file(file.string());
  root.check_keys({"seed", "robots", "layers"});
  Experiment e;
  e.file = file;
  if (auto s = root.get("seed")) e.seed = read_seed(*s);
  if (auto r = root.get("robots")) e.robots = read_robots(*r);
  const ConfigNode list = root.at("layers");
  if (!list.is_list() || list.items().empty()) list.fail("a list of one or more layers");
  std::vector<Layer> layers;
  std::vector<ConfigNode> nodes;
  std::map<std::string, std::size_t> index;
  for (const ConfigNode& node : list.items()) {
    node.expect_map();
    node.check_keys(kLayerKeys);
    const bool refine = node.has("refine") || node.has("seam");
    if (node.has("refine") && node.has("seam")) {
      node.at("seam").fail("refine: or seam:, not both");
    }
    if (refine) {
      for (const char* key : {"task", "space", "space_file", "uses", "reopen", "concurrent"}) {
        if (node.has(key)) {
          node.at(key).fail(std::string("no '") + key +
                            "' in a refine or seam layer (it learns in the task of the layer its "
                            "`in:` names, its space the parameters it names)");
        }
      }
      node.check_keys(kRefineLayerKeys);
    }
    const BackendConfig backend;  // the experiment's, set for every layer by the stack
    // A refine layer's task is set below, from the layer it refines in.
    LearnConfig config{file,
                       "",
                       1,
                       1,
                       backend,
                       refine ? node : node.at("task"),
                       ParameterSpace(),
                       node.at("learner"),
                       1,
                       {},
                       1,
                       {}};
    Layer layer{node.at("name").as_string(), std::move(config), {}, {}, std::nullopt, std::nullopt};
    // Names become folder names (DIR/layers/<name>) and seed labels.
    if (!is_plain_folder_name(layer.name)) node.at("name").fail(kFolderNameRule);
    if (index.contains(layer.name)) {
      node.at("name").fail(
          "a name no other layer has",
          quote_input(layer.name) + " again (also layer " + std::to_string(index[layer.name] + 1) + ")");
    }
    index[layer.name] = layers.size();
    layer.config.file = file;
    layer.config.layer = layer.name;
    if (refine) {
      read_learning_settings(node, layer.config);
    } else {
      read_layer_settings(node, layer.config);
      const ConfigNode task_name = layer.config.task.at("name");
      if (!is_task(task_name.as_string())) {
        task_name.fail("one of the tasks {" + join(task_names(), ", ") + "}");
      }
    }
    layers.push_back(std::move(layer));
    nodes.push_back(node);
  }
  for (std::size_t i = 0; i < layers.size(); ++i) {
    const auto uses = nodes[i].get("uses");
    if (!uses) continue;
    if (!uses->is_list()) uses->fail("a list of lower layer names");
    const std::string task = layers[i].config.task.at("name").as_string();
    const std::vector<TaskInput>& inputs = task_inputs(task);
    std::set<std::string> settings;
    for (const ConfigNode& item : uses->items()) {
      LayerUse use = read_use(item, task, inputs);
      if (!index.contains(use.layer)) {
        item.fail("the name of a layer of this file {" +
                      join(
                          [&] {
                            std::vector<std::string> n;
                            for (const Layer& l : layers) n.push_back(l.name);
                            return n;
                          }(),
                          ", ") +
                      "}",
                  quote_input(use.layer));
      }
      if (use.layer == layers[i].name) {
        item.fail("a lower layer", "the layer itself (a cycle: " + use.layer + " uses itself)");
      }
      if (!settings.insert(use.setting).second) {
        item.fail("one result per setting", "a second result for '" + use.setting + "'");
      }
      if (layers[i].config.task.has(use.setting)) {
        layers[i]
            .config.task.at(use.setting)
            .fail("no '" + use.setting + "' (uses: hands this setting the result of layer '" +
                  use.layer + "')");
      }
      layers[i].uses.push_back(use);
    }
  }
  // A lower parameter is re-opened by one layer at most (the layers above it are handed one
  // joint result). A refinement or seam comes after the layers it names have learned and writes
  // its refined lower result as a part of its own, so several may refine one parameter; each
  // names a parameter once.
  std::map<std::string, std::string> reopened;
  for (std::size_t i = 0; i < layers.size(); ++i) {
    std::map<std::string, std::string> refined;
    if (const auto refine = nodes[i].get("refine")) {
      read_refine(*refine, i, layers, nodes, index, refined, false);
      continue;
    }
    if (const auto seam = nodes[i].get("seam")) {
      read_refine(*seam, i, layers, nodes, index, refined, true);
      continue;
    }
    for (const char* key : {"reopen", "concurrent", "hold"}) {
      if (layers[i].config.task.has(key)) {
        layers[i].config.task.at(key).fail(
            std::string("no task.") + key +
            " in a stack (the layer's `reopen:`, `concurrent:`, `refine:` and `seam:` keys say "
            "how layers overlap)");
      }
    }
    if (const auto concurrent = nodes[i].get("concurrent")) {
      if (nodes[i].has("reopen")) concurrent->fail("reopen: or concurrent:, not both");
      // Like a refinement, a concurrent layer writes its refined lower result as a part of its
      // own, so it may learn parameters another layer re-opens; it names each once.
      read_concurrent(*concurrent, layers[i], layers, index, refined);
      continue;
    }
    const auto entries = nodes[i].get("reopen");
    if (!entries) continue;
    if (!entries->is_list() || entries->items().empty()) {
      entries->fail("a list of {layer: NAME, parameters: [...]}, one per lower layer");
    }
    std::set<std::string> lowers;
    for (const ConfigNode& item : entries->items()) {
      item.expect_map();
      item.check_keys({"layer", "parameters"});
      const ConfigNode name = item.at("layer");
      const std::string lower = name.as_string();
      bool used = false;
      for (const LayerUse& u : layers[i].uses) used = used || u.layer == lower;
      if (!used) {
        name.fail("a layer this layer uses (it re-opens parameters of a result it is handed)",
                  quote_input(lower));
      }
      if (!lowers.insert(lower).second) {
        name.fail("one entry per lower layer", quote_input(lower) + " again");
      }
      layers[i].reopen.push_back(read_reopen(item, layers[i], layers[index.at(lower)], reopened));
    }
  }
  for (std::size_t i : training_order(layers, nodes)) e.layers.push_back(layers[i]);
  return e;
}

YAML::Node check_experiment(const Experiment& e) {
  const TempFolder stand_ins;
  std::map<std::string, fs::path> results;
  std::map<std::string, const Layer*> by_name;
  YAML::Node resolved(YAML::NodeType::Map);
  resolved["seed"] = std::to_string(e.seed);
  resolved["robots"] = std::to_string(e.robots);
  YAML::Node layers(YAML::NodeType::Sequence);
  for (const Layer& layer : e.layers) {
    const Seed seed = Seed(e.seed).child(layer.name);
    const auto [c, task] = [&] {
      try {
        LearnConfig config = with_inputs(layer, results);
        auto built = make_task(config.task, config.space, config.dir());
        return std::pair{std::move(config), std::move(built)};
      } catch (const InputError& err) {
        blame_lower_layer(err, layer, stand_ins.path());
      }
    }();
    const auto learner = make_learner(c.learner, c.space, seed.child("learner"));
    // What the layers above will be handed in its place until it has learned; a refine layer
    // hands up the lower layer's result, refined.
    const fs::path stand_in = stand_ins.path() / (layer.name + ".yaml");
    if (layer.refine) {
      fs::copy_file(results.at(layer.refine->layer), stand_in);
    } else {
      write_policy_file(
          stand_in, c.space, c.space.initial(),
          {{"task", task->name()}, {"layer", layer.name}, {"stand_in", "initial policy"}});
    }
    results[layer.name] = stand_in;

    YAML::Node out(YAML::NodeType::Map);
    out["name"] = layer.name;
    YAML::Node uses(YAML::NodeType::Sequence);
    for (const LayerUse& u : layer.uses) {
      YAML::Node entry(YAML::NodeType::Map);
      entry["layer"] = u.layer;
      entry["as"] = u.setting;
      entry.SetStyle(YAML::EmitterStyle::Flow);
      uses.push_back(entry);
    }
    out["uses"] = uses;
    if (layer.refine) {
      YAML::Node refine(YAML::NodeType::Map);
      refine["layer"] = layer.refine->layer;
      refine["in"] = layer.refine->in;
      if (layer.refine->seam) refine["as"] = layer.reopen.at(0).setting;
      refine["parameters"] = parameters_yaml(layer.reopen.at(0).parameters);
      if (layer.refine->seam && !layer.config.space.dimensions().empty()) {
        refine["own"] = parameters_yaml(layer.config.space.dimensions());
      }
      out[layer.refine->seam ? "seam" : "refine"] = refine;
    } else if (layer.concurrent) {
      YAML::Node concurrent(YAML::NodeType::Map);
      concurrent["layer"] = layer.reopen.at(0).layer;
      concurrent["parameters"] = parameters_yaml(layer.reopen.at(0).parameters);
      concurrent["every"] = std::to_string(layer.concurrent->every);
      concurrent["weight"] = fmt_num(layer.concurrent->weight);
      concurrent["from"] = layer.concurrent->from_initial ? "initial" : "learned";
      out["concurrent"] = concurrent;
    } else if (!layer.reopen.empty()) {
      YAML::Node reopen(YAML::NodeType::Sequence);
      for (const LayerReopen& r : layer.reopen) {
        YAML::Node entry(YAML::NodeType::Map);
        entry["layer"] = r.layer;
        entry["parameters"] = parameters_yaml(r.parameters);
        reopen.push_back(entry);
      }
      out["reopen"] = reopen;
    }
    // The layer's own space: the joint space is made from the lower results when it starts.
    LearnConfig own = c;
    own.space = layer.config.space;
    const YAML::Node full = resolved_config(own, learner->settings());
    for (const auto& kv : full) {
      const std::string key = kv.first.Scalar();
      if (key == "layer" || key == "seed" || key == "robots" || key == "backend") continue;
      out[key] = kv.second;
    }
    for (const LayerUse& u : layer.uses) out["task"].remove(u.setting);
    out["task"].remove("reopen");
    out["task"].remove("concurrent");
    out["task"].remove("hold");
    if (layer.refine) {  // its uses, task and space follow from the layers refine: names
      out.remove("uses");
      out.remove("task");
      out.remove("space");
    }
    layers.push_back(out);
  }
  resolved["layers"] = layers;
  return resolved;
}

}  // namespace laylearn
