#include "compare/comparison_measure.hpp"

#include <algorithm>
#include <fstream>
#include <iterator>
#include <string>

#include "core/config_node.hpp"
#include "core/errors.hpp"
#include "core/jsonl_log.hpp"
#include "core/policy_file.hpp"
#include "core/run_log_records.hpp"
#include "eval/measurement.hpp"

namespace laylearn {

Seed fresh_trials_seed(std::uint64_t run_seed, const std::string& layer) {
  return Seed(run_seed).child(layer).child("final");  // as run_learning's final evaluation
}

RunTrace read_run_trace(const std::filesystem::path& file, const ParameterSpace& space) {
  RunTrace trace;
  CurveSample at;
  // The one rule (core/jsonl_log.hpp): a torn last line, from a run killed mid-line, is not read.
  const std::vector<IterationRecord> records = read_log_records<IterationRecord>(file);
  for (std::size_t i = 0; i < records.size(); ++i) {
    const IterationRecord& r = records[i];
    const std::string where = file.string() + ":" + std::to_string(i + 1);
    if (i == 0) {
      trace.recommendations.push_back(space.from_json(r.base, where + " base"));
      trace.points.push_back(at);
    }
    at.trials += r.trials();
    r.add_robot_seconds(at.robot_seconds);
    at.iteration = static_cast<std::int64_t>(i + 1);
    trace.recommendations.push_back(space.from_json(r.next_base, where + " next_base"));
    trace.points.push_back(at);
  }
  if (trace.recommendations.empty()) {
    throw InputError(file.string(), "", "at least one iteration", "an empty log");
  }
  return trace;
}

std::vector<EvalJob> fresh_jobs(const Policy& policy, int trials, const FreshTrials& fresh) {
  if (fresh.block_trials <= 0) return {{policy, trials, fresh.seed}};
  return fresh_trial_jobs(policy, trials, fresh.block_trials, fresh.seed.child("block"));
}

namespace {

// The task's aggregate of the trials of the jobs `which`.
double aggregate_of(const Task& task, const std::vector<EvalResult>& results,
                    const std::vector<std::size_t>& which) {
  if (which.size() == 1) return results[which[0]].score;
  std::vector<TrialOutcome> all;
  for (std::size_t j : which)
    all.insert(all.end(), results[j].trials.begin(), results[j].trials.end());
  return task.aggregate(all);
}

}  // namespace

double fresh_score(const Task& task, Evaluator& evaluator, const Policy& policy, int trials,
                   const FreshTrials& fresh) {
  const std::vector<EvalJob> jobs = fresh_jobs(policy, trials, fresh);
  const auto results = evaluator.evaluate(jobs, [](std::size_t, int, const TrialOutcome&) {});
  std::vector<std::size_t> all(jobs.size());
  for (std::size_t j = 0; j < all.size(); ++j) all[j] = j;
  return aggregate_of(task, results, all);
}

RunMeasure measure_run(const RunDirectory& dir, const ParameterSpace& space, const Task& task,
                       Evaluator& evaluator, const FreshTrials& fresh, int curve_trials,
                       int final_trials) {
  RunTrace trace = read_run_trace(dir.iterations(), space);
  // One batch for the whole run, so every robot is busy. An evaluation asked for twice (a
  // policy recommended again, or the final policy's first blocks, which are its curve point's)
  // runs once: its trials are the same.
  std::vector<EvalJob> jobs;
  std::vector<std::vector<std::size_t>> jobs_of;  // measurement -> its jobs
  const auto add = [&](const Policy& p, int trials) {
    std::vector<std::size_t> mine;
    for (const EvalJob& job : fresh_jobs(p, trials, fresh)) {
      const std::size_t j =
          static_cast<std::size_t>(std::find(jobs.begin(), jobs.end(), job) - jobs.begin());
      if (j == jobs.size()) jobs.push_back(job);
      mine.push_back(j);
    }
    jobs_of.push_back(std::move(mine));
    return jobs_of.size() - 1;
  };
  std::vector<std::size_t> measurement_of;  // recommendation -> measurement
  for (const Policy& p : trace.recommendations) measurement_of.push_back(add(p, curve_trials));
  const bool blocks = fresh.block_trials > 0;
  const std::size_t final_measurement =
      blocks ? add(read_policy_file(dir.result().string(), space), final_trials) : 0;
  const std::vector<EvalResult> results =
      evaluator.evaluate(jobs, [](std::size_t, int, const TrialOutcome&) {});
  RunMeasure m;
  m.curve = trace.points;
  for (std::size_t i = 0; i < m.curve.size(); ++i) {
    m.curve[i].score = aggregate_of(task, results, jobs_of[measurement_of[i]]);
  }
  m.trials = m.curve.back().trials;
  m.robot_seconds = m.curve.back().robot_seconds;
  m.final_score = blocks ? aggregate_of(task, results, jobs_of[final_measurement])
                         : ConfigNode::load_file(dir.result().string()).at("score").as_double();
  return m;
}

nlohmann::json RunMeasure::to_json() const {
  nlohmann::json points = nlohmann::json::array();
  for (const CurveSample& p : curve) {
    points.push_back({{"iteration", p.iteration},
                      {"trials", p.trials},
                      {"robot_seconds", p.robot_seconds},
                      {"score", p.score}});
  }
  return {{"final_score", final_score},
          {"trials", trials},
          {"robot_seconds", robot_seconds},
          {"curve", points}};
}

RunMeasure RunMeasure::from_json(const nlohmann::json& j) {
  RunMeasure m;
  m.final_score = j.at("final_score").get<double>();
  m.trials = j.at("trials").get<std::int64_t>();
  m.robot_seconds = j.at("robot_seconds").get<double>();
  for (const auto& p : j.at("curve")) {
    m.curve.push_back({p.at("iteration").get<std::int64_t>(), p.at("trials").get<std::int64_t>(),
                       p.at("robot_seconds").get<double>(), p.at("score").get<double>()});
  }
  return m;
}

}  // namespace laylearn
