#include "reproduce/reproduction.hpp"

#include <nlohmann/json.hpp>

#include <fstream>
#include <map>
#include <memory>
#include <string>

#include "core/atomic_file.hpp"
#include "core/errors.hpp"
#include "core/format.hpp"
#include "core/policy_file.hpp"
#include "layered/stack.hpp"
#include "report/report.hpp"
#include "reproduce/evaluations.hpp"
#include "reproduce/paper_report.hpp"
#include "reproduce/plan.hpp"
#include "tasks/ball_acquisition.hpp"
#include "tasks/task_registry.hpp"

namespace laylearn {
namespace fs = std::filesystem;
using ojson = nlohmann::ordered_json;
namespace {

const Layer& layer_named(const Experiment& e, const std::string& name) {
  for (const Layer& l : e.layers) {
    if (l.name == name) return l;
  }
  throw std::logic_error("no layer " + name);
}

fs::path result_of(const StackDirectory& dir, const std::string& layer) {
  return dir.layer(layer) / "result.yaml";
}

// A resumed reproduction keeps its plan: the first differing key is named.
void check_saved_plan(const fs::path& file, const ojson& now) {
  std::ifstream in(file, std::ios::binary);
  const ojson saved = ojson::parse(in, nullptr, false);
  if (saved.is_discarded()) {
    throw InputError(file.string(), "", "the plan of the reproduction (JSON)", "something else");
  }
  for (const auto& [key, value] : now.items()) {
    if (key == "evaluations") {
      for (const auto& [k, v] : value.items()) {
        if (!saved.contains(key) || !saved[key].contains(k) || saved[key][k] != v) {
          throw InputError(
              file.string(), key + "." + k, v.dump() + " (a resumed reproduction keeps its plan)",
              saved.contains(key) && saved[key].contains(k) ? saved[key][k].dump() : "nothing");
        }
      }
    } else if (!saved.contains(key) || saved[key] != value) {
      throw InputError(file.string(), key,
                       value.dump() + " (a resumed reproduction keeps its plan)",
                       saved.contains(key) ? saved[key].dump() : "nothing");
    }
  }
}

StackResults read_stack_results(const ReproducePlan& plan, const StackDirectory& dir) {
  const Experiment& e = plan.experiment;
  StackResults r;
  r.gait_space = layer_named(e, gait_layer_name("A")).config.space;
  r.acquisition_space = layer_named(e, acquisition_layer_name("A")).config.space;
  for (const std::string& g : plan.gaits) {
    r.gait[g] = read_policy_file(result_of(dir, gait_layer_name(g)).string(), r.gait_space);
    r.best[g] =
        read_policy_file(result_of(dir, acquisition_layer_name(g)).string(), r.acquisition_space);
  }
  r.curve_a = read_run_trace(dir.layer(acquisition_layer_name("A")) / "iterations.jsonl",
                             r.acquisition_space);
  return r;
}

}  // namespace

ReproduceSummary run_reproduction(const ReproduceRequest& req, std::ostream& progress,
                                   LearningObserver* observer) {
  ReproducePlan plan = read_reproduce_plan(req.plan, req.seed, req.robots);
  for (Layer& l : plan.experiment.layers) {
    l.config.backend = apply_backend_override(l.config.backend, req.backend);
  }
  const StackDirectory dir{fs::absolute(req.out).lexically_normal()};
  const fs::path plan_file = dir.root / "reproduce-plan.json";
  const ojson plan_json = plan.to_json();
  if (req.resume && fs::exists(plan_file)) check_saved_plan(plan_file, plan_json);

  progress << "reproduce: plan " << plan.file.string() << ", stack " << plan.stack.string()
           << " for gaits " << join(plan.gaits, ", ") << " (" << plan.experiment.layers.size()
           << " layers), seed " << plan.experiment.seed << ", "
           << plan.experiment.robots << " robot(s)" << std::endl;
  run_stack(plan.experiment, dir.root, req.resume, progress, observer);
  if (!fs::exists(plan_file)) write_file_atomically(plan_file, plan_json.dump(2) + "\n");

  const StackResults results = read_stack_results(plan, dir);
  const EvaluationPlan evaluations = plan_evaluations(plan.sizes, results);
  EvaluationLog log(dir.root / "evaluations.jsonl", evaluations);
  progress << "evaluations: " << evaluations.evaluations.size() << " planned, " << log.done()
           << " finished earlier" << std::endl;

  const auto make = [&](EvaluationKind kind, const std::string& gait) -> EvaluationTask {
    if (kind == EvaluationKind::speed) {
      const LearnConfig& c = layer_named(plan.experiment, gait_layer_name("A")).config;
      return {make_task(c.task, c.space, c.dir()), c.task, c.dir()};
    }
    const Layer& layer = layer_named(plan.experiment, acquisition_layer_name(gait));
    const LearnConfig c =
        with_inputs(layer, {{gait_layer_name(gait), result_of(dir, gait_layer_name(gait))}});
    std::unique_ptr<Task> task = make_task(c.task, c.space, c.dir());
    if (kind == EvaluationKind::trace) {
      auto* acquisition = dynamic_cast<BallAcquisition*>(task.get());
      if (acquisition == nullptr) throw std::logic_error("trace: not a ball_acquisition task");
      acquisition->set_tracing(true);
    }
    return {std::move(task), c.task, c.dir()};
  };
  const auto write_traces = [&](const Task& task, const std::vector<Seed>& seeds) {
    const auto& acquisition = dynamic_cast<const BallAcquisition&>(task);
    std::string text;
    int next_trial = 0;
    for (const Seed& s : seeds) text += acquisition.traces().take_numbered(s.value(), next_trial);
    const std::string relative = "layers/" + acquisition_layer_name("A") + "/traces.jsonl";
    write_file_atomically(dir.root / relative, text);
    return relative;
  };
  // Every layer of a stack has the experiment's backend; the evaluations use it too.
  const BackendConfig& backend = layer_named(plan.experiment, gait_layer_name("A")).config.backend;
  run_evaluations(evaluations, plan.experiment.seed, plan.experiment.robots, backend, make,
                  write_traces,
                  log, dir.root / "evaluation-timings.jsonl", progress);

  std::string fig5 = "plots/fig5.svg";
  try {
    fs::create_directories(dir.root / "plots");
    write_svg_plot(fig5_plot(plan, evaluations, log.lines()), dir.root / fig5);
  } catch (const PlotError& e) {
    progress << "warning: no Fig. 5 plot: " << e.what() << std::endl;
    fig5.clear();
  }
  const ReportFiles files =
      write_report(dir.root, progress, paper_report(plan, evaluations, log.lines(), results, fig5));
  progress << "reproduce: finished; report: " << files.markdown.string() << std::endl;
  return {dir.root, files.markdown};
}

}  // namespace laylearn
