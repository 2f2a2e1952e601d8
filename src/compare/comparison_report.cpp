#include "compare/comparison_report.hpp"

#include <algorithm>
#include <sstream>

#include "core/format.hpp"

namespace laylearn {
namespace {

using ojson = nlohmann::ordered_json;

ojson interval_json(const std::optional<Bounds95>& ci) {
  if (!ci) return nullptr;
  return ojson::array({ci->lo, ci->hi});
}

ojson optional_json(const std::optional<double>& v) {
  if (!v) return nullptr;
  return *v;
}

std::string fraction_key(double f) { return fmt_fixed(f, 1); }

// Trials and robot time until the learner's mean curve first reaches `level`, and per seed.
ojson reach_json(const LearnerOutcome& l, double level) {
  std::vector<std::vector<CurveSample>> curves;
  for (const RunMeasure& r : l.runs) curves.push_back(r.curve);
  const auto by_trials = mean_step_curve(curves, CurveAxis::trials);
  const auto by_seconds = mean_step_curve(curves, CurveAxis::robot_seconds);
  ojson per_seed = ojson::array();
  int reached = 0;
  for (const RunMeasure& r : l.runs) {
    const std::optional<CurveSample> p = first_reach(std::span<const CurveSample>(r.curve), level);
    per_seed.push_back(p ? ojson(p->trials) : ojson(nullptr));
    reached += p ? 1 : 0;
  }
  const std::optional<double> t = first_reach(std::span<const MeanCurvePoint>(by_trials), level);
  return {{"level", level},
          {"trials", t ? ojson(static_cast<std::int64_t>(*t)) : ojson(nullptr)},
          {"robot_seconds",
           optional_json(first_reach(std::span<const MeanCurvePoint>(by_seconds), level))},
          {"seeds_reached", reached},
          {"trials_per_seed", per_seed}};
}

ojson learner_json(const LearnerOutcome& l,
                   const std::vector<std::pair<std::string, double>>& levels,
                   double reference_level) {
  std::vector<double> finals, trials, seconds;
  for (const RunMeasure& r : l.runs) {
    finals.push_back(r.final_score);
    trials.push_back(static_cast<double>(r.trials));
    seconds.push_back(r.robot_seconds);
  }
  const MeanInterval final_score = mean_ci95(finals);
  ojson j = {{"settings", ojson(l.settings)},
             {"final_score_mean", final_score.mean},
             {"final_score_ci95", interval_json(final_score.ci95)}};
  if (!final_score.ci95) j["final_score_ci95_note"] = "one seed: no interval over seeds";
  j["final_scores"] = finals;
  ojson to_fraction = ojson::object();
  for (const auto& [key, level] : levels) to_fraction[key] = reach_json(l, level);
  j["trials_to_fraction"] = to_fraction;
  j["trials_to_reference"] = reach_json(l, reference_level);
  std::vector<std::vector<CurveSample>> curves;
  for (const RunMeasure& r : l.runs) curves.push_back(r.curve);
  ojson curve = ojson::array();
  for (const MeanCurvePoint& p : mean_step_curve(curves, CurveAxis::trials)) {
    curve.push_back({{"trials", static_cast<std::int64_t>(p.x)},
                     {"score", p.mean},
                     {"ci95", interval_json(p.ci95)}});
  }
  j["curve"] = curve;
  j["trials"] = mean_ci95(trials).mean;
  j["robot_seconds"] = mean_ci95(seconds).mean;
  ojson runs = ojson::array();
  for (std::size_t s = 0; s < l.runs.size(); ++s) {
    ojson points = ojson::array();
    for (const CurveSample& p : l.runs[s].curve) {
      points.push_back({{"iteration", p.iteration},
                        {"trials", p.trials},
                        {"robot_seconds", p.robot_seconds},
                        {"score", p.score}});
    }
    runs.push_back({{"seed", s + 1},
                    {"final_score", l.runs[s].final_score},
                    {"trials", l.runs[s].trials},
                    {"robot_seconds", l.runs[s].robot_seconds},
                    {"curve", points}});
  }
  j["runs"] = runs;
  return j;
}

std::string num(const ojson& v) {
  if (v.is_null()) return "-";
  return fmt_fixed(v.get<double>(), 3);
}

std::string reach_cell(const ojson& r, std::size_t seeds) {
  const std::string of =
      " (" + std::to_string(r["seeds_reached"].get<int>()) + "/" + std::to_string(seeds) + ")";
  if (r["trials"].is_null()) return "not reached" + of;
  return std::to_string(r["trials"].get<std::int64_t>()) + of;
}

std::string interval_cell(const ojson& ci) {
  if (ci.is_null()) return "(one seed)";
  return "[" + num(ci[0]) + ", " + num(ci[1]) + "]";
}

// Who reaches the reference learner's final level in the fewest trials (mean curves).
std::string reading(const ojson& c) {
  const std::string ref = c["reference"]["learner"];
  const ojson& learners = c["learners"];
  std::vector<std::pair<std::int64_t, std::string>> reached;
  std::vector<std::string> missed;
  for (const auto& [name, l] : learners.items()) {
    const ojson& t = l["trials_to_reference"]["trials"];
    if (t.is_null()) {
      missed.push_back(name);
    } else {
      reached.emplace_back(t.get<std::int64_t>(), name);
    }
  }
  std::stable_sort(reached.begin(), reached.end(),
                   [](const auto& a, const auto& b) { return a.first < b.first; });
  std::ostringstream s;
  s << ref << "'s final level is " << num(c["reference"]["score"]) << " (mean over "
    << c["seeds"].size() << " seeds). ";
  const ojson& ref_trials = learners[ref]["trials_to_reference"]["trials"];
  if (!reached.empty()) {
    s << "Learning trials until the mean curve first reaches it: ";
    for (std::size_t i = 0; i < reached.size(); ++i) {
      s << (i ? ", " : "") << reached[i].second << " " << reached[i].first;
      if (!ref_trials.is_null() && reached[i].second != ref && ref_trials.get<std::int64_t>() > 0) {
        s << " (" << fmt_sig(static_cast<double>(reached[i].first) / ref_trials.get<double>(), 2)
          << " x " << ref << "'s)";
      }
    }
    s << ". ";
  }
  if (!missed.empty()) {
    s << "Not reached within " << c["budget_trials"].get<std::int64_t>()
      << " trials: " << join(missed, ", ") << ". ";
  }
  s << "Best final level: " << c["best_final"]["learner"].get<std::string>() << " at "
    << num(c["best_final"]["score"]) << ".";
  return s.str();
}

}  // namespace

std::string reference_learner(const std::vector<LearnerOutcome>& learners) {
  for (const LearnerOutcome& l : learners) {
    if (l.name == "policy_gradient") return l.name;
  }
  return learners.at(0).name;
}

ojson comparison_json(const ComparisonInput& in) {
  const MeanInterval initial = mean_ci95(in.initial_scores);
  std::string best_name;
  double best = 0, reference = 0;
  const std::string ref = reference_learner(in.learners);
  for (const LearnerOutcome& l : in.learners) {
    std::vector<double> finals;
    for (const RunMeasure& r : l.runs) finals.push_back(r.final_score);
    const double m = mean_ci95(finals).mean;
    if (best_name.empty() || m > best) best_name = l.name, best = m;
    if (l.name == ref) reference = m;
  }
  // A fraction f of the improvement from the initial policy to the best final level; f = 1 is
  // the best level itself, exactly. Without an improvement there is nothing to take fractions
  // of (the levels would lie at or below the initial policy, "reached" before any learning).
  const bool improved = best > initial.mean;
  std::vector<std::pair<std::string, double>> levels;
  for (double f : kFractions) {
    if (!improved) break;
    levels.emplace_back(fraction_key(f),
                        f == 1.0 ? best : initial.mean + f * (best - initial.mean));
  }
  ojson seeds = ojson::array();
  for (std::size_t s = 1; s <= in.initial_scores.size(); ++s) seeds.push_back(s);
  ojson j = {{"config", in.config},
             {"layer", in.layer},
             {"task", in.task},
             {"score_unit", in.score_unit},
             {"score_range",
              in.score_range ? ojson::array({in.score_range->lo, in.score_range->hi}) : ojson()},
             {"seeds", seeds},
             {"budget_trials", in.budget_trials},
             {"trials_per_policy", in.trials_per_policy},
             {"final_trials", in.final_trials},
             {"curve_trials", in.curve_trials},
             {"initial_policy",
              {{"score_mean", initial.mean},
               {"score_ci95", interval_json(initial.ci95)},
               {"scores", in.initial_scores}}},
             {"best_final", {{"learner", best_name}, {"score", best}}},
             {"reference", {{"learner", ref}, {"score", reference}}}};
  if (in.measure_block_trials > 0) j["measure_block_trials"] = in.measure_block_trials;
  if (!in.learners_to_run.empty()) {
    j["partial"] = true;
    j["learners_to_run"] = in.learners_to_run;
  }
  ojson fraction_levels = ojson::object();
  for (const auto& [key, level] : levels) fraction_levels[key] = level;
  j["fraction_levels"] = fraction_levels;
  if (!improved) {
    j["fractions_note"] =
        "no learner's final level is above the initial policy's: no improvement to take "
        "fractions of";
  }
  ojson learners = ojson::object();
  for (const LearnerOutcome& l : in.learners) learners[l.name] = learner_json(l, levels, reference);
  j["learners"] = learners;
  return j;
}

std::string comparison_markdown(const ojson& c) {
  const std::size_t seeds = c["seeds"].size();
  const std::string ref = c["reference"]["learner"];
  std::ostringstream s;
  s << "# Comparison of learners: " << c["layer"].get<std::string>() << "\n\n"
    << "Config `" << c["config"].get<std::string>() << "`, task `" << c["task"].get<std::string>()
    << "` (score: " << c["score_unit"].get<std::string>() << ", higher is better); seeds 1-"
    << seeds << "; " << c["budget_trials"].get<std::int64_t>() << " learning trials per run ("
    << c["trials_per_policy"].get<int>()
    << " per policy). Final score: the run's recommendation on " << c["final_trials"].get<int>()
    << " fresh trials, the same trials for every learner of a "
    << "seed; the interval is a 95% t-interval over seeds. Curves: each recommendation on "
    << c["curve_trials"].get<int>() << " of those trials (docs/comparison.md).";
  if (c.contains("measure_block_trials")) {
    s << " Fresh trials run in evaluations of " << c["measure_block_trials"].get<int>()
      << ", each starting afresh.";
  }
  s << "\n\n";
  if (c.contains("learners_to_run")) {
    std::vector<std::string> to_run;
    for (const ojson& n : c["learners_to_run"]) to_run.push_back(n.get<std::string>());
    s << "**Partial: " << c["learners"].size() << " of " << c["learners"].size() + to_run.size()
      << " learners finished; still to run: " << join(to_run, ", ")
      << ".** The best final level, the fractions and the reading are among the finished "
         "learners only; the comparison rewrites these files as each learner finishes (an "
         "interrupted one continues with --resume).\n\n";
  }
  const ojson& init = c["initial_policy"];
  s << "Initial policy: " << num(init["score_mean"]) << " " << interval_cell(init["score_ci95"])
    << ". Best final level: " << num(c["best_final"]["score"]) << " ("
    << c["best_final"]["learner"].get<std::string>() << ").\n\n";
  if (c.contains("fractions_note")) {
    s << "No learner's final level is above the initial policy's, so there is no improvement to "
         "take fractions of: the table gives the final scores and the trials to "
      << ref << "'s level only.\n\n";
  } else {
    s << "Trials to a fraction f of the improvement from the initial policy to the best final "
         "level (level = initial + f x (best - initial)), first reached by the mean curve over "
         "seeds; in brackets the seeds whose own curve reaches it.\n\n";
  }
  s << "| learner | final score | 95% interval |";
  for (const auto& [key, level] : c["fraction_levels"].items()) {
    s << " to " << key << " (" << num(level) << ") |";
  }
  s << " to " << ref << "'s level | learning trials | robot time (h) |\n|---|---|---|";
  for (std::size_t i = 0; i < c["fraction_levels"].size() + 3; ++i) s << "---|";
  s << "\n";
  for (const auto& [name, l] : c["learners"].items()) {
    s << "| " << name << " | " << num(l["final_score_mean"]) << " | "
      << interval_cell(l["final_score_ci95"]) << " |";
    for (const auto& [key, r] : l["trials_to_fraction"].items())
      s << " " << reach_cell(r, seeds) << " |";
    s << " " << reach_cell(l["trials_to_reference"], seeds) << " | "
      << fmt_num(l["trials"].get<double>()) << " | "
      << fmt_fixed(l["robot_seconds"].get<double>() / 3600, 2) << " |\n";
  }
  s << "\n**Reading.** " << reading(c) << "\n\n"
    << "Per-seed final scores, curves and settings: comparison.json. Plot: comparison.svg.\n";
  return s.str();
}

}  // namespace laylearn
