#include "layered/layer.hpp"

#include <algorithm>
#include <stdexcept>

#include "core/config_node.hpp"
#include "core/format.hpp"
#include "core/policy_file.hpp"
#include "tasks/reopened_task.hpp"

namespace laylearn {

LearnConfig with_inputs(const Layer& layer,
                        const std::map<std::string, std::filesystem::path>& results) {
  LearnConfig c = layer.config;
  // A deep copy of the task node, so the experiment's tree is never changed (layers learning at
  // once each build their own); it keeps its file and key path, so a task's complaint about the
  // file it was handed still points at the layer in the experiment file.
  c.task = c.task.clone();
  YAML::Node task = c.task.yaml();
  for (const LayerUse& use : layer.uses) {
    const auto it = results.find(use.layer);
    if (it == results.end()) throw std::logic_error("with_inputs: no result for " + use.layer);
    task[use.setting] = it->second.string();
    c.input_settings.push_back(use.setting);
  }
  if (layer.reopen.empty()) return c;
  std::vector<Dimension> joint = c.space.dimensions();
  // A seam's own parameters start from the held upper policy's learned values.
  if (layer.refine && !joint.empty()) {
    const auto held = results.find(layer.refine->in);
    if (held == results.end())
      throw std::logic_error("with_inputs: no result for " + layer.refine->in);
    const ConfigNode policy = ConfigNode::load_file(held->second.string()).at("policy");
    for (Dimension& d : joint)
      d.initial = std::clamp(policy.at(d.name).as_double(), d.lower, d.upper);
  }
  YAML::Node reopen(YAML::NodeType::Map);
  for (const LayerReopen& r : layer.reopen) {
    const PolicySetting lower = read_policy_setting(c.task.at(r.setting), c.dir());
    YAML::Node names(YAML::NodeType::Sequence);
    for (const Dimension& d : r.parameters) {
      Dimension j = d;
      j.name = reopened_dimension(r.setting, d.name);
      // From the lower layer's learned value, or (concurrent, from: initial) its initial one.
      const bool from_initial = layer.concurrent && layer.concurrent->from_initial;
      j.initial = std::clamp(from_initial ? d.initial : lower.policy.at(d.name).as_double(),
                             d.lower, d.upper);
      joint.push_back(j);
      names.push_back(d.name);
    }
    names.SetStyle(YAML::EmitterStyle::Flow);
    reopen[r.setting] = names;
  }
  task["reopen"] = reopen;
  if (layer.concurrent) {
    YAML::Node entry(YAML::NodeType::Map);
    entry["task"] = YAML::Clone(layer.concurrent->task.yaml());
    entry["space"] = space_yaml(layer.concurrent->space);
    entry["every"] = std::to_string(layer.concurrent->every);
    entry["weight"] = fmt_num(layer.concurrent->weight);
    YAML::Node concurrent(YAML::NodeType::Map);
    concurrent[layer.reopen.at(0).setting] = entry;
    task["concurrent"] = concurrent;
  }
  c.space = ParameterSpace(std::move(joint));
  return c;
}

}  // namespace laylearn
