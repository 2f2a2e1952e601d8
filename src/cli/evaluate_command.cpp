// laylearn evaluate CONFIG [--policy FILE] [--gait FILE] --trials N [--seed K] [--robots R]
//                  [--trials-out FILE] [--json] [--backend threads|command|mpi ...]
// Any layer's policy on fresh trials, whatever its task (a shipped one, or one a program
// registered): the trials split into the layer's own evaluations, run on the backend chosen, and
// summed up as the task declares (Task::summarise).
#include <nlohmann/json.hpp>

#include <filesystem>
#include <iostream>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "cli/backend_options.hpp"
#include "cli/commands.hpp"
#include "cli/shared_options.hpp"
#include "cli/trials_out.hpp"
#include "core/atomic_file.hpp"
#include "core/errors.hpp"
#include "core/excerpt.hpp"
#include "core/format.hpp"
#include "core/policy_file.hpp"
#include "eval/measurement.hpp"
#include "runs/learn_config.hpp"
#include "runs/learning_run.hpp"
#include "tasks/task_registry.hpp"

namespace laylearn::cli {
namespace {

struct EvaluateOptions {
  std::string config;
  std::optional<std::string> policy, gait, trials_out;
  int trials = 0;
  std::optional<int> robots;
  std::uint64_t seed = 1;
  bool json = false;
  BackendOverride backend;
};

namespace fs = std::filesystem;

void evaluate(const EvaluateOptions& o) {
  // Everything is read and checked before any trial runs.
  if (!fs::is_regular_file(o.config))
    throw InputError("", "CONFIG", "a learn config file",
                     quote_input(o.config, 300) + ", which does not exist");
  if (o.gait && !fs::is_regular_file(*o.gait))
    throw InputError("", "--gait", "an existing gait file",
                     quote_input(*o.gait, 300) + ", which does not exist");
  // The config as `learn` resolves it: --gait replaces the task's gait, --robots and --backend
  // the config's.
  LearnRequest request;
  request.config = o.config;
  request.gait = o.gait;
  request.robots = o.robots;
  request.backend = o.backend;
  const LearnConfig config = resolve_learn_request(request);
  const Policy policy =
      o.policy ? read_policy_file(*o.policy, config.space) : config.space.initial();
  const std::string policy_name = o.policy ? *o.policy : "the initial policy";
  check_trials_out(o.trials_out);
  const std::unique_ptr<Task> task = make_task(config.task, config.space, config.dir());

  // Evaluations of the layer's own size (trials_per_policy), seeded by their index, so the trials
  // are the same for any --robots and any backend.
  const int block = config.trials_per_policy;
  const std::vector<EvalJob> jobs =
      fresh_trial_jobs(policy, o.trials, block, Seed(o.seed).child("evaluate"));
  MeasuringRobots measuring(*task, config.backend, config.task, config.dir(), config.robots,
                            &std::cerr);
  std::vector<int> finished(jobs.size(), 0);
  std::size_t evaluations_done = 0;
  long trials_done = 0;
  const JobTrialCallback progress = [&](std::size_t job, int, const TrialOutcome&) {
    ++trials_done;
    if (++finished[job] == jobs[job].trials)
      std::cerr << "evaluation " << ++evaluations_done << "/" << jobs.size() << ": " << trials_done
                << "/" << o.trials << " trials" << std::endl;
  };
  const std::vector<EvalResult> results = measuring.measure(jobs, progress);
  const std::vector<TrialOutcome> trials = all_trials(results);

  if (o.trials_out) write_file_atomically(*o.trials_out, trial_lines(results, TrialValue::number));
  nlohmann::ordered_json summary;
  summary["layer"] = config.layer;
  summary["task"] = task->name();
  summary["policy"] = config.space.to_ordered_json(policy);
  summary["seed"] = o.seed;
  summary["evaluations"] = {{"count", jobs.size()}, {"trials_per_evaluation", block}};
  const nlohmann::ordered_json declared = task->summarise(trials);
  for (auto it = declared.begin(); it != declared.end(); ++it) summary[it.key()] = it.value();
  if (o.json) {
    std::cout << summary.dump() << std::endl;
    return;
  }
  std::cout << config.layer << " (" << task->name() << "), " << policy_name << ": score "
            << fmt_sig(summary["score"].get<double>(), 6) << " " << task->score_unit();
  if (!summary["ci95"].is_null()) {
    const auto& ci = summary["ci95"];
    std::cout << " (mean trial value " << fmt_sig(summary["mean_value"].get<double>(), 6)
              << ", 95% " << ci["method"].get<std::string>() << " interval "
              << fmt_sig(ci["lo"].get<double>(), 6) << " to " << fmt_sig(ci["hi"].get<double>(), 6)
              << ")";
  }
  std::cout << " over " << trials.size() << " trials in " << jobs.size() << " evaluations of up to "
            << block << ", " << fmt_fixed(summary["robot_seconds"].get<double>(), 1)
            << " s of robot time; --json for all the task reports" << std::endl;
}

}  // namespace

void add_evaluate_command(CLI::App& app) {
  auto* cmd = app.add_subcommand(
      "evaluate",
      "Measure any layer's policy on fresh trials: a learn config names the task, and the "
      "task sums the trials up (docs/evaluator.md)");

  auto o = std::make_shared<EvaluateOptions>();
  cmd->add_option("config", o->config, "A learn config (docs/configs.md): the task and its space")
      ->required();
  cmd->add_option(
      "--policy", o->policy,
      "The policy file, e.g. a run's result.yaml (default: the space's initial policy)");
  cmd->add_option("--gait", o->gait,
                  "Replaces the task's gait setting, as for learn (e.g. a stack's learned gait)");
  cmd->add_option("--trials", o->trials,
                  "Number of fresh trials, run as evaluations of the config's trials_per_policy")
      ->required()
      ->check(CLI::Range(1, 1000000));
  add_seed_option(*cmd, o->seed,
                  "Seed (evaluation j uses Seed(K).child(\"evaluate\").child(j), as acquisition "
                  "evaluate)");
  add_robots_option(*cmd, o->robots, "Robots evaluating in parallel (default: the config's)");
  cmd->add_option("--trials-out", o->trials_out,
                  "Write one JSON line per trial: its value, robot time and what the task logged");
  cmd->add_flag("--json", o->json, "Print the summary as JSON");
  add_backend_options(*cmd, o->backend);
  cmd->callback([o] {
    bool served = false;
    const std::unique_ptr<MpiSession> mpi = start_mpi(served);
    if (!served) evaluate(*o);
  });
}

}  // namespace laylearn::cli
