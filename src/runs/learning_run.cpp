#include "runs/learning_run.hpp"

#include <nlohmann/json.hpp>

#include <chrono>
#include <cstdint>
#include <cstdio>
#include <iomanip>
#include <sstream>

#include "core/atomic_file.hpp"
#include "core/errors.hpp"
#include "core/format.hpp"
#include "core/jsonl_log.hpp"
#include "core/policy_file.hpp"
#include "core/run_log_records.hpp"
#include "core/seed.hpp"
#include "core/sha256.hpp"
#include "core/stop_request.hpp"
#include "eval/backend.hpp"
#include "eval/evaluator.hpp"
#include "eval/robot_pool.hpp"
#include "learn/registry.hpp"
#include "runs/checkpoint.hpp"
#include "runs/learn_config.hpp"
#include "runs/learning_observer.hpp"
#include "runs/progress_estimate.hpp"
#include "runs/run_directory.hpp"
#include "tasks/reopened_task.hpp"
#include "tasks/task_registry.hpp"

namespace laylearn {
namespace {

using ojson = nlohmann::ordered_json;
using Clock = std::chrono::steady_clock;

ojson named(const ParameterSpace& space, const Policy& p) {
  ojson j = ojson::object();
  for (std::size_t i = 0; i < space.size(); ++i) j[space[i].name] = p[static_cast<Eigen::Index>(i)];
  return j;
}

// Objects keyed by parameter names are logged in the space's order, the rest as they are.
ojson in_space_order(const ParameterSpace& space, const nlohmann::json& v) {
  ojson plain = v;  // nlohmann converts between its json types directly
  if (!v.is_object()) return plain;
  ojson out = ojson::object();
  for (const auto& name : space.names()) {
    if (v.contains(name)) out[name] = plain[name];
  }
  for (const auto& [key, value] : plain.items()) {
    if (!out.contains(key)) out[key] = value;
  }
  return out;
}

// A line of trials.jsonl; `iteration` none for the final evaluation.
std::string trial_line(std::optional<std::int64_t> iteration, std::size_t policy, int trial,
                       const TrialOutcome& t) {
  return TrialRecord{.iteration = iteration,
                     .policy = static_cast<std::int64_t>(policy),
                     .trial = trial,
                     .outcome = LoggedTrial::of(t)}
      .to_json()
      .dump();
}

// Everything needed to recompute the update from the log alone (docs/run-directory.md).
IterationRecord iteration_record(std::int64_t i, const Learner& learner,
                                 const ParameterSpace& space, const Policy& base,
                                 std::span<const Candidate> batch,
                                 std::span<const EvalResult> results) {
  IterationRecord r{.iteration = i,
                    .learner = learner.name(),
                    .base = named(space, base),
                    .increments = in_space_order(space, space.increments_json()),
                    .bounds = in_space_order(space, space.bounds_json()),
                    .settings = learner.settings(),
                    .policies = {},
                    .next_base = named(space, learner.recommend())};
  for (std::size_t p = 0; p < batch.size(); ++p) {
    LoggedPolicy entry{.values = named(space, batch[p].values),
                       .annotations = ojson::object(),
                       .score = results[p].score,
                       .trials = {}};
    for (const auto& [k, v] : batch[p].annotations.items()) {
      entry.annotations[k] = in_space_order(space, v);
    }
    for (const TrialOutcome& t : results[p].trials) entry.trials.push_back(LoggedTrial::of(t));
    r.policies.push_back(std::move(entry));
  }
  return r;
}

// parts/ of a run whose task re-opens lower-layer parameters (docs/layered-learning.md): the
// task's own parameters and each refined lower policy, each a policy file of its own, so
// `acquisition evaluate --policy parts/own.yaml --gait parts/gait.yaml` measures what was learned.
void write_reopened_parts(const LearnConfig& config, const RunDirectory& dir, const Policy& joint) {
  const ReopenedSplit split = split_reopened_policy(config.task, config.space, joint, config.dir());
  const std::filesystem::path parts = dir.root / "parts";
  std::filesystem::create_directories(parts);
  write_policy_file(parts / "own.yaml", split.own_space, split.own,
                    {{"task", config.task.at("name").as_string()},
                     {"layer", config.layer},
                     {"part_of", "result.yaml"}});
  for (const ReopenedSplit::Lower& lower : split.lowers) {
    write_file_atomically(
        parts / (lower.setting + ".yaml"),
        format_policy_file(
            lower.policy,
            {{"setting", lower.setting},
             {"refined_by", config.layer},
             {"part_of", "result.yaml"},
             {"original",
              lower.file.empty()
                  ? "inline in task." + lower.setting
                  : std::filesystem::absolute(lower.file).lexically_normal().string()}}));
  }
}

double seconds_since(Clock::time_point t) {
  return std::chrono::duration<double>(Clock::now() - t).count();
}

std::string fixed(double v, int digits) { return fmt_fixed(v, digits); }
std::string brief(double v) { return fmt_sig(v, 4); }

void append_timing(JsonlLog& log, const ojson& j) { log.append(j.dump()); }

}  // namespace

LearnConfig resolve_learn_request(const LearnRequest& req) {
  LearnConfig config = read_learn_config(req.config);
  if (req.gait) {
    // The task's gait entry is replaced by the file given, as an absolute path (a relative
    // --gait is relative to where the command runs, not to the config's folder).
    if (!config.task.has("gait")) {
      throw InputError(config.file.string(), "task.gait", "a task with a gait setting for --gait",
                       "a '" + config.task.get_string("name", "?") + "' task without one");
    }
    YAML::Node task = config.task.yaml();
    task["gait"] = std::filesystem::absolute(*req.gait).lexically_normal().string();
  }
  if (req.seed) config.seed = *req.seed;
  if (req.robots) config.robots = robots_override(*req.robots);
  config.backend = apply_backend_override(config.backend, req.backend);
  return config;
}

LearnSummary run_learning(const LearnRequest& req, std::ostream& progress,
                          LearningObserver* observer) {
  const LearnConfig config = resolve_learn_request(req);
  if (observer != nullptr) {
    const LearnConfig* runs[] = {&config};
    observer->check(runs);
  }
  return run_learning(config, req.out, req.resume, progress,
                      {.pool = nullptr, .observer = observer, .label = {}, .reopened_parts = true});
}

LearnSummary run_learning(const LearnConfig& config, const std::filesystem::path& out, bool resume,
                          std::ostream& progress, const LearningHooks& hooks) {
  RobotPool* const pool = hooks.pool;
  // Everything is built and checked before the output directory is touched.
  const Seed layer_seed = Seed(config.seed).child(config.layer);
  const std::unique_ptr<Task> task = make_task(config.task, config.space, config.dir());
  const bool parts = hooks.reopened_parts && config.task.has("reopen");
  if (parts && config.task.at("reopen").has("own")) {
    config.task.at("reopen").at("own").fail(
        "a setting other than 'own' (parts/own.yaml holds the task's own parameters)");
  }
  const std::unique_ptr<Learner> learner =
      make_learner(config.learner, config.space, layer_seed.child("learner"));
  const YAML::Node resolved = resolved_config(config, learner->settings());
  const RunDirectory dir{out};

  Checkpoint cp;
  cp.layer = config.layer;
  cp.learner = learner->name();
  cp.learner_state = learner->state();
  cp.iterations_log = cp.trials_log = LogPrefix{0, sha256_hex("")};
  cp.timings_log = cp.iterations_log;
  // A folder left by a run stopped before its first checkpoint holds nothing learned: a fresh
  // start or --resume takes it over.
  const bool unstarted = holds_only_unstarted_run(dir);
  if (unstarted) {
    progress << dir.root.string()
             << " holds only the config of a run stopped before its first checkpoint (nothing "
                "was learned): starting the run afresh in it"
             << std::endl;
    resume = false;
  } else if (resume) {
    cp = check_resumable_run(dir, resolved, config.layer, config.space, *learner,
                             config.input_settings);
    cp.result_sha256.reset();  // the result is written again
    if (cp.unverified) {
      progress << "warning: " << dir.checkpoint().string()
               << " is of format 1 (written before checkpoints carried digests): it and the logs "
                  "are cross-checked but cannot be verified byte for byte"
               << std::endl;
    }
  } else {
    check_new_run_directory(dir);
  }
  const std::unique_ptr<Evaluator> evaluator_ptr =
      pool != nullptr && config.backend.kind == BackendKind::threads
          ? std::make_unique<PoolEvaluator>(*pool, *task)
          : make_evaluator(config.backend, *task, config.task, config.space, config.dir(),
                           config.robots, &progress);
  Evaluator& evaluator = *evaluator_ptr;

  if (resume) {
    truncate_logs(dir, cp);
    for (const std::string& s : update_moved_inputs(dir, resolved, config.input_settings)) {
      progress << "  the lower result of task." << s << " is now " << resolved["task"][s].Scalar()
               << " (the stack was moved or copied): config.yaml says so" << std::endl;
    }
  } else {
    if (unstarted) remove_unstarted_run(dir);
    std::filesystem::create_directories(dir.root);
    write_file_atomically(dir.config(), to_yaml_text(resolved));
    write_checkpoint(dir.checkpoint(), cp);
  }
  JsonlLog iterations_log(dir.iterations());
  JsonlLog trials_log(dir.trials());
  JsonlLog timings_log(dir.timings());
  if (resume) append_timing(timings_log, {{"resumed_after_iteration", cp.iterations}});

  const Clock::time_point start = Clock::now();
  const std::string limit =
      config.budget.iterations ? "/" + std::to_string(*config.budget.iterations) : "";
  // The ETA divides by this process's own trials and wall time (the observer's time included:
  // it is part of what the rest of the run will take).
  std::int64_t session_trials = 0;
  const auto where = [&](std::int64_t final_trials_done, double final_robot_seconds) {
    const ProgressCounts c{.iterations = cp.iterations,
                           .iterations_budget = config.budget.iterations,
                           .trials = cp.trials,
                           .trials_budget = config.budget.trials,
                           .final_trials = config.final_trials - final_trials_done,
                           .session_trials = session_trials + final_trials_done,
                           .session_wall_seconds = seconds_since(start)};
    return LearningProgress{.dir = dir.root,
                            .label = hooks.label,
                            .iterations = cp.iterations,
                            .iterations_budget = config.budget.iterations,
                            .trials = cp.trials,
                            .trials_planned = planned_learning_trials(c),
                            .final_trials = config.final_trials,
                            .robot_seconds = cp.robot_seconds + final_robot_seconds,
                            .elapsed_seconds = c.session_wall_seconds,
                            .eta_seconds = eta_seconds(c),
                            .best_score = cp.best_score,
                            .finished = final_trials_done > 0};
  };
  if (hooks.observer != nullptr) hooks.observer->started(config, where(0, 0), learner->recommend());
  while (!(config.budget.iterations && cp.iterations >= *config.budget.iterations)) {
    const std::int64_t i = cp.iterations;
    const Policy base = learner->recommend();
    const std::vector<Candidate> batch = learner->ask();
    const auto needed = static_cast<std::int64_t>(batch.size()) * config.trials_per_policy;
    if (config.budget.trials && cp.trials + needed > *config.budget.trials) {
      if (i == 0)
        progress << "warning: the trial budget allows no iteration of " << needed << " trials"
                 << std::endl;
      break;
    }
    std::vector<EvalJob> jobs;
    for (std::size_t p = 0; p < batch.size(); ++p) {
      jobs.push_back({batch[p].values, config.trials_per_policy,
                      layer_seed.child(static_cast<std::uint64_t>(i)).child(p)});
    }
    const Clock::time_point t0 = Clock::now();
    std::vector<EvalResult> results;
    try {
      results = evaluator.evaluate(jobs, [&](std::size_t job, int trial, const TrialOutcome& o) {
        // A stop signal ends the iteration at the robots' next trials; the resume starts it
        // again from the last checkpoint (docs/reliability.md, "Signals").
        throw_if_stop_requested();
        trials_log.append(trial_line(i, job, trial, o));
      });
    } catch (const RobotFailure& e) {
      throw RobotFailure(std::string(e.what()) + ". The run stopped in iteration " +
                         std::to_string(i + 1) + "; its checkpoint holds the " +
                         std::to_string(cp.iterations) +
                         " complete iterations (continue with --resume)");
    }
    std::vector<Evaluated> told;
    std::optional<double> base_score;
    for (std::size_t p = 0; p < batch.size(); ++p) {
      told.push_back({batch[p], results[p].score});
      cp.robot_seconds += results[p].robot_seconds;
      if (!cp.best_score || results[p].score > *cp.best_score) cp.best_score = results[p].score;
      if (!base_score && batch[p].values == base) base_score = results[p].score;
    }
    learner->tell(told);
    iterations_log.append(
        iteration_record(i, *learner, config.space, base, batch, results).to_json().dump());
    append_timing(timings_log, {{"iteration", i}, {"wall_seconds", seconds_since(t0)}});
    iterations_log.sync();
    trials_log.sync();
    timings_log.sync();
    // The checkpoint vouches only for bytes already on disk.
    cp.iterations = i + 1;
    cp.trials += needed;
    cp.iterations_log = {iterations_log.size(), iterations_log.sha256()};
    cp.trials_log = {trials_log.size(), trials_log.sha256()};
    cp.timings_log = LogPrefix{timings_log.size(), timings_log.sha256()};
    cp.learner_state = learner->state();
    write_checkpoint(dir.checkpoint(), cp);
    session_trials += needed;
    const LearningProgress now = where(0, 0);
    progress << hooks.label << (hooks.label.empty() ? "" : ", ") << "iteration " << i + 1
             << limit << ": base score " << (base_score ? brief(*base_score) : std::string("-"))
             << ", best so far " << brief(*cp.best_score) << ", trials " << cp.trials
             << (now.trials_planned ? "/" + std::to_string(*now.trials_planned) + " (+" +
                                          std::to_string(config.final_trials) + " final)"
                                    : std::string())
             << ", robot time " << fixed(cp.robot_seconds, 1) << " s, elapsed "
             << fixed(now.elapsed_seconds, 1) << " s, " << eta_text(now.eta_seconds) << std::endl;
    if (hooks.observer != nullptr) hooks.observer->iterated(config, now, learner->recommend());
  }

  // The recommendation's own estimate, from trials no learning decision has seen.
  const Policy recommended = learner->recommend();
  const EvalJob final_job{recommended, config.final_trials, layer_seed.child("final")};
  const Clock::time_point t0 = Clock::now();
  const EvalResult final_result = evaluator.evaluate(
      std::span(&final_job, 1), [&](std::size_t, int trial, const TrialOutcome& o) {
        throw_if_stop_requested();
        trials_log.append(trial_line(std::nullopt, 0, trial, o));
      })[0];
  trials_log.sync();
  append_timing(timings_log, {{"final", true}, {"wall_seconds", seconds_since(t0)}});

  LearnSummary s{.result_file = dir.result(),
                 .score = final_result.score,
                 .score_unit = task->score_unit(),
                 .iterations = cp.iterations,
                 .trials = cp.trials + config.final_trials,
                 .robot_seconds = cp.robot_seconds + final_result.robot_seconds};
  const std::string result =
      format_policy_file(config.space, recommended,
                         {{"task", task->name()},
                          {"layer", config.layer},
                          {"learner", learner->name()},
                          {"score", s.score},
                          {"score_unit", s.score_unit},
                          {"final_trials", std::int64_t{config.final_trials}},
                          {"iterations", s.iterations},
                          {"trials", s.trials},
                          {"robot_seconds", s.robot_seconds},
                          {"seed", config.seed <= static_cast<std::uint64_t>(INT64_MAX)
                                       ? PolicyFileValue(static_cast<std::int64_t>(config.seed))
                                       : PolicyFileValue(std::to_string(config.seed))}});
  // The checkpoint names the result before it exists (the logs it vouches for stay those of the
  // last iteration): a result found later without a stack's record of it can be told genuine.
  cp.result_sha256 = sha256_hex(result);
  write_checkpoint(dir.checkpoint(), cp);
  // The parts first: a run killed between them and the result resumes and writes both again,
  // identically; a finished run always has its parts.
  if (parts) write_reopened_parts(config, dir, recommended);
  write_file_atomically(dir.result(), result);
  if (hooks.observer != nullptr) {
    hooks.observer->finished(config, where(config.final_trials, final_result.robot_seconds),
                             recommended);
  }
  return s;
}

}  // namespace laylearn
