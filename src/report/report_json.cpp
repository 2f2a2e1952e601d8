#include <cmath>

#include "report/report.hpp"

namespace laylearn {
namespace {

using ojson = nlohmann::ordered_json;

ojson interval_json(const std::optional<Interval>& i) {
  if (!i) return nullptr;
  return ojson::array({i->lo, i->hi});
}

}  // namespace

ojson report_json(const RunReport& run) {
  ojson layers = ojson::object();
  int position = 0;
  for (const LayerReport& l : run.layers) {
    ojson initial = ojson::object(), final_policy = nullptr;
    for (const PolicyRow& p : l.policy) initial[p.name] = p.initial;
    if (!l.policy.empty() && l.policy.front().final_value) {
      final_policy = ojson::object();
      for (const PolicyRow& p : l.policy) final_policy[p.name] = *p.final_value;
    }
    ojson final_score = nullptr;
    if (l.final_score) {
      final_score = {
          {"value", l.final_score->value},
          {"trials", l.final_score->trials},
          {"ci95", interval_json(l.final_score->ci95)},
          {"interval", l.final_score->ci95 ? ojson(l.final_score->ci95->method) : ojson()}};
    }
    ojson curve = ojson::array();
    for (const CurvePoint& c : l.curve) {
      curve.push_back({{"iteration", c.iteration},
                       {"score", c.score},
                       {"source", c.source},
                       {"trials", c.trials},
                       {"ci95", interval_json(c.ci95)}});
    }
    ojson outcomes = ojson::object();
    for (const OutcomeCount& o : l.outcomes) {
      outcomes[o.name] = {{"learning", o.learning},
                          {"learning_trials", o.learning_trials},
                          {"final", o.final_count},
                          {"final_trials", o.final_trials}};
    }
    ojson uses = ojson::array();
    for (const std::string& u : l.uses) uses.push_back(u);
    layers[l.name] = {{"position", position++},
                      {"status", l.status},
                      {"task", l.task},
                      {"learner", l.learner},
                      {"uses", uses},
                      {"score_unit", l.score_unit},
                      {"binary", l.binary},
                      {"initial_policy", initial},
                      {"final_policy", final_policy},
                      {"final_score", final_score},
                      {"iterations", l.iterations},
                      {"trials", l.trials},
                      {"robot_seconds", l.robot_seconds},
                      {"curve", curve},
                      {"outcomes", outcomes}};
    if (!l.reopened.empty()) layers[l.name]["reopened"] = l.reopened;
    if (!l.held.empty()) layers[l.name]["held"] = l.held;
    if (!l.concurrent.empty()) layers[l.name]["concurrent"] = l.concurrent;
    for (const LayerReport::Refined& f : l.refined) {
      layers[l.name]["refined"][f.layer] = {{"score", f.score},
                                            {"score_unit", f.score_unit},
                                            {"trials", f.trials},
                                            {"score_of_the_original", f.score_of_the_original}};
    }
  }
  ojson meta = {{"kind", run.kind}, {"seed", run.seed ? ojson(*run.seed) : ojson()}};
  return {{"run", meta}, {"layers", layers}};
}

}  // namespace laylearn
