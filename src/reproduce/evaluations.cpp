#include "reproduce/evaluations.hpp"

#include <algorithm>
#include <chrono>
#include <fstream>
#include <stdexcept>

#include "core/errors.hpp"
#include "core/jsonl_log.hpp"
#include "core/stop_request.hpp"
#include "eval/measurement.hpp"
#include "runs/progress_estimate.hpp"
#include "tasks/acquisition_summary.hpp"
#include "tasks/traversal_summary.hpp"

namespace laylearn {
namespace fs = std::filesystem;
using ojson = nlohmann::ordered_json;
namespace {

constexpr int kTraversalsPerJob = 3;  // as `gait traverse` and the gait layer's policies
constexpr int kTrialsPerJob = 12;     // as learning (Fig. 4, n = 12) and `acquisition evaluate`

bool same_trials(const PlannedEvaluation& a, const PlannedEvaluation& b) {
  return a.kind == b.kind && a.gait == b.gait && a.trial_set == b.trial_set &&
         a.trials == b.trials && a.values.size() == b.values.size() && a.values == b.values;
}

PlannedEvaluation evaluation(EvaluationKind kind, const std::string& gait,
                             const std::string& policy_of, const ParameterSpace& space,
                             const Policy& p, int trial_set, int trials) {
  PlannedEvaluation e;
  e.kind = kind;
  e.gait = gait;
  e.policy_of = policy_of;
  e.values = p;
  e.policy = ojson(space.to_json(p));
  e.trial_set = trial_set;
  e.trials = trials;
  return e;
}

// Runs of consecutive evaluations share a task (and one batch of the evaluator).
std::string task_key(const PlannedEvaluation& e) {
  return to_string(e.kind) + (e.kind == EvaluationKind::speed ? "" : "/" + e.gait);
}

ojson result_line(const PlannedEvaluation& e, const std::vector<TrialOutcome>& trials) {
  ojson line = e.spec();
  double robot_seconds = 0;
  for (const TrialOutcome& t : trials) robot_seconds += t.robot_seconds;
  if (e.kind == EvaluationKind::speed) {
    const TraversalSummary sum = TraversalSummary::of(trials);
    line["speed_mm_s"] = sum.mean_speed_mm_s();
    line["speeds_mm_s"] = sum.speeds_mm_s;
    line["falls"] = sum.falls;
  } else {
    const AcquisitionSummary sum = AcquisitionSummary::of(trials);
    line["successes"] = sum.successes;
    line["success_rate"] = sum.success_rate();
    line["near_wall"] = {{"trials", sum.near_wall_trials}, {"successes", sum.near_wall_successes}};
    line["timeouts"] = sum.timeouts;
    line["falls"] = sum.falls;
    line["ball_under_robot"] = sum.ball_under_robot;
    line["captures_under_chin"] = sum.captures_under_chin;
    if (sum.unstable > 0) line["unstable"] = sum.unstable;  // as AcquisitionSummary::to_json
  }
  line["robot_seconds"] = robot_seconds;
  return line;
}

}  // namespace

std::string to_string(EvaluationKind k) {
  switch (k) {
    case EvaluationKind::speed:
      return "speed";
    case EvaluationKind::acquisition:
      return "acquisition";
    case EvaluationKind::trace:
      return "trace";
  }
  return "?";
}

ojson PlannedEvaluation::spec() const {
  ojson j;
  j["id"] = id;
  j["kind"] = to_string(kind);
  j["gait"] = gait;
  j["policy_of"] = policy_of;
  j["policy"] = policy;
  if (kind != EvaluationKind::speed) j["trial_set"] = trial_set;
  j["trials"] = trials;
  return j;
}

std::size_t EvaluationPlan::add(const std::string& role, PlannedEvaluation e) {
  for (std::size_t i = 0; i < evaluations.size(); ++i) {
    if (same_trials(evaluations[i], e)) return roles[role] = i;
  }
  e.id = role;
  evaluations.push_back(std::move(e));
  return roles[role] = evaluations.size() - 1;
}

const PlannedEvaluation& EvaluationPlan::at(const std::string& role) const {
  const auto it = roles.find(role);
  if (it == roles.end()) throw std::logic_error("no evaluation planned as " + role);
  return evaluations.at(it->second);
}

EvaluationPlan plan_evaluations(const EvaluationSizes& s, const StackResults& r) {
  using K = EvaluationKind;
  const ParameterSpace& gs = r.gait_space;
  const ParameterSpace& as = r.acquisition_space;
  const Policy initial = as.initial();
  EvaluationPlan plan;
  // Gait speeds: the initial gait, then each learned gait, on the same traversals.
  plan.add("speed/initial", evaluation(K::speed, "initial", "initial gait", gs, gs.initial(), 0,
                                       s.speed_traversals));
  for (const auto& [g, gait] : r.gait) {
    plan.add("speed/" + g,
             evaluation(K::speed, g, "gait " + g, gs, gait, 0, s.speed_traversals));
  }
  // Gait A: the initial and best policy on `repeats` trial sets, then Fig. 5's curve on set 0
  // (its first and last points are usually the initial and best policy's first evaluation).
  for (int k = 0; k < s.repeats; ++k) {
    plan.add("initial/A/r" + std::to_string(k),
             evaluation(K::acquisition, "A", "initial", as, initial, k, s.repeat_trials));
  }
  for (int k = 0; k < s.repeats; ++k) {
    plan.add("best/A/r" + std::to_string(k),
             evaluation(K::acquisition, "A", "best A", as, r.best.at("A"), k, s.repeat_trials));
  }
  for (std::size_t i = 0; i < r.curve_a.recommendations.size(); ++i) {
    const CurveSample& at = r.curve_a.points[i];
    const std::string name = "iteration " + std::to_string(i) + " of A";
    const std::size_t e = plan.add(
        "curve/A/" + std::to_string(i),
        evaluation(K::acquisition, "A", name, as, r.curve_a.recommendations[i], 0, s.curve_trials));
    plan.curve.push_back({static_cast<long>(i), static_cast<long>(at.trials), at.robot_seconds, e});
  }
  // Gaits B and C: their own initial and best policy, and gait A's best (Table IV), on set 0.
  for (const auto& [g, gait] : r.gait) {
    if (g == "A") continue;
    plan.add("initial/" + g + "/r0",
             evaluation(K::acquisition, g, "initial", as, initial, 0, s.table_trials));
    plan.add("best/" + g + "/r0",
             evaluation(K::acquisition, g, "best " + g, as, r.best.at(g), 0, s.table_trials));
    plan.add("cross/A/" + g,
             evaluation(K::acquisition, g, "best A", as, r.best.at("A"), 0, s.cross_trials));
  }
  if (s.trace_trials > 0) {
    plan.add("traces/A",
             evaluation(K::trace, "A", "best A", as, r.best.at("A"), 0, s.trace_trials));
  }
  return plan;
}

std::vector<EvalJob> evaluation_jobs(const PlannedEvaluation& e, std::uint64_t seed) {
  const Seed root = Seed(seed).child("reproduce");
  const bool speed = e.kind == EvaluationKind::speed;
  const Seed base = speed ? root.child("speed")
                          : root.child("trials").child(static_cast<std::uint64_t>(e.trial_set));
  return fresh_trial_jobs(e.values, e.trials, speed ? kTraversalsPerJob : kTrialsPerJob, base);
}

EvaluationLog::EvaluationLog(const fs::path& file, const EvaluationPlan& plan) : file_(file) {
  std::error_code ec;
  if (!fs::exists(file_, ec)) return;
  std::ifstream in(file_, std::ios::binary);
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  // The one rule (core/jsonl_log.hpp): a torn last line is not read, and it is cut off below.
  for_each_jsonl_object<ojson>(text, file_.string(), "an evaluation record (docs/reproduce.md)",
                               [&](ojson&& line, std::int64_t n) {
    const std::string where = file_.string() + ":" + std::to_string(n);
    if (lines_.size() >= plan.evaluations.size()) {
      throw InputError(
          where, "",
          "at most " + std::to_string(plan.evaluations.size()) + " evaluations (the plan's)",
          "more");
    }
    const ojson spec = plan.evaluations[lines_.size()].spec();
    for (const auto& [key, value] : spec.items()) {
      if (!line.contains(key) || line[key] != value) {
        throw InputError(
            where, key,
            "the plan's evaluation " + spec["id"].get<std::string>() + ": " + value.dump(),
            line.contains(key) ? line[key].dump() : "nothing");
      }
    }
    lines_.push_back(std::move(line));
  });
  cut_torn_last_line(file_);
}

void EvaluationLog::append(const ojson& line) {
  JsonlLog log(file_);
  log.append(line.dump());
  log.sync();
  lines_.push_back(line);
}

void run_evaluations(const EvaluationPlan& plan, std::uint64_t seed, int robots,
                     const BackendConfig& backend,
                     const EvaluationTaskMaker& make_task, const TraceWriter& write_traces,
                     EvaluationLog& log, const fs::path& timings, std::ostream& progress) {
  const std::size_t n = plan.evaluations.size();
  cut_torn_last_line(timings);
  JsonlLog timing_log(timings);
  // How long is left: the trials (traversals count as trials) still to run times the wall
  // seconds per trial measured in this process so far. Traversals and acquisition trials differ
  // in length, so it is an estimate that settles as the evaluations go on.
  std::int64_t to_run = 0, run_here = 0;
  for (std::size_t e = log.done(); e < n; ++e) to_run += plan.evaluations[e].trials;
  const auto phase_start = std::chrono::steady_clock::now();
  const auto eta = [&] {
    if (run_here == 0) return eta_text(std::nullopt);
    const double wall =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - phase_start).count();
    return eta_text(static_cast<double>(to_run - run_here) * wall / static_cast<double>(run_here));
  };
  while (log.done() < n) {
    // The next batch: the pending evaluations that run on the same task as the first of them.
    const std::size_t first = log.done();
    std::size_t last = first + 1;
    const std::string key = task_key(plan.evaluations[first]);
    while (last < n && task_key(plan.evaluations[last]) == key) ++last;
    const PlannedEvaluation& head = plan.evaluations[first];
    long trials_total = 0;
    for (std::size_t e = first; e < last; ++e) trials_total += plan.evaluations[e].trials;
    progress << "evaluations " << first + 1 << "-" << last << "/" << n << ": "
             << (head.kind == EvaluationKind::speed ? std::string("gait traversals")
                                                    : "ball acquisition on gait " + head.gait)
             << (head.kind == EvaluationKind::trace ? " (traced)" : "") << ", " << trials_total
             << (head.kind == EvaluationKind::speed ? " traversals" : " trials") << std::endl;
    const EvaluationTask made = make_task(head.kind, head.gait);
    const Task* task = made.task.get();

    std::vector<EvalJob> jobs;
    std::vector<std::size_t> job_evaluation;
    std::vector<std::size_t> first_job(last - first), remaining(last - first);
    for (std::size_t e = first; e < last; ++e) {
      first_job[e - first] = jobs.size();
      remaining[e - first] = static_cast<std::size_t>(plan.evaluations[e].trials);
      for (EvalJob& job : evaluation_jobs(plan.evaluations[e], seed)) {
        jobs.push_back(std::move(job));
        job_evaluation.push_back(e);
      }
    }
    std::vector<std::vector<TrialOutcome>> outcomes(jobs.size());
    for (std::size_t j = 0; j < jobs.size(); ++j) outcomes[j].resize(jobs[j].trials);
    const auto started = std::chrono::steady_clock::now();
    std::size_t next = first;  // the next evaluation to log
    const auto finish = [&](std::size_t e) {
      std::vector<TrialOutcome> all;
      const std::size_t end = e + 1 < last ? first_job[e + 1 - first] : jobs.size();
      for (std::size_t j = first_job[e - first]; j < end; ++j) {
        all.insert(all.end(), outcomes[j].begin(), outcomes[j].end());
      }
      return result_line(plan.evaluations[e], all);
    };
    const auto log_finished = [&] {
      while (next < last && remaining[next - first] == 0 &&
             plan.evaluations[next].kind != EvaluationKind::trace) {
        log.append(finish(next));
        const double wall =
            std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
        timing_log.append(
            ojson({{"id", plan.evaluations[next].id}, {"batch_wall_seconds", wall}}).dump());
        ++next;
      }
    };
    const bool traced = head.kind == EvaluationKind::trace;
    if (traced && backend.kind != BackendKind::threads) {
      progress << "  traced in this process (simulated robots): a " << backend_name(backend.kind)
               << " robot keeps no trace it could send" << std::endl;
    }
    MeasuringRobots robots_of(*task, traced ? BackendConfig{} : backend, made.node, made.dir,
                              robots, &progress);
    robots_of.measure(jobs, [&](std::size_t job, int trial, const TrialOutcome& o) {
      throw_if_stop_requested();  // the evaluations logged so far stay; a resume runs the rest
      outcomes[job][static_cast<std::size_t>(trial)] = o;
      const std::size_t e = job_evaluation[job];
      const PlannedEvaluation& pe = plan.evaluations[e];
      const std::size_t left = --remaining[e - first];
      ++run_here;
      if (left == 0 || (pe.trials - static_cast<int>(left)) % kTrialsPerJob == 0) {
        progress << "  evaluation " << e + 1 << "/" << n << " " << pe.id << " (" << pe.policy_of
                 << (pe.kind == EvaluationKind::speed ? "" : " on gait " + pe.gait)
                 << "): " << pe.trials - static_cast<int>(left) << "/" << pe.trials
                 << (pe.kind == EvaluationKind::speed ? " traversals" : " trials") << "; "
                 << run_here << "/" << to_run << " trials of the evaluations, " << eta()
                 << std::endl;
      }
      log_finished();
    });
    if (head.kind != EvaluationKind::trace && next != last) {
      throw std::logic_error("run_evaluations: a batch ended with evaluations unlogged");
    }
    if (head.kind == EvaluationKind::trace) {
      for (std::size_t e = first; e < last; ++e) {
        std::vector<Seed> seeds;
        const std::size_t end = e + 1 < last ? first_job[e + 1 - first] : jobs.size();
        for (std::size_t j = first_job[e - first]; j < end; ++j) seeds.push_back(jobs[j].seed);
        ojson line = finish(e);
        line["trace_file"] = write_traces(*task, seeds);
        log.append(line);
        const double wall =
            std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
        timing_log.append(
            ojson({{"id", plan.evaluations[e].id}, {"batch_wall_seconds", wall}}).dump());
        progress << "  traces: " << line["trace_file"].get<std::string>() << std::endl;
      }
    }
  }
}

}  // namespace laylearn
