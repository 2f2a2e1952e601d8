#include "reproduce/paper_report.hpp"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <map>
#include <optional>
#include <sstream>

#include "core/format.hpp"
#include "core/stats.hpp"

namespace laylearn {
namespace {

using ojson = nlohmann::ordered_json;

// Fidelman & Stone (2004) on the physical ERS-7 (facts section 4).
struct PaperPolicy {
  double success;
  std::vector<double> values;  // slowdown_dist, slowdown_factor, capture_angle, capture_dist,
                               // turn_cutoff
};
const std::map<std::string, double> kPaperInitialSuccess = {{"A", 0.26}, {"B", 0.14}, {"C", 0.14}};
const std::map<std::string, PaperPolicy> kPaperBest = {{"A", {0.77, {193, 1, 32, 155, 80}}},
                                                       {"B", {0.84, {187, 1, 19, 155, 69}}},
                                                       {"C", {0.52, {228, 1, 31, 129, 84}}}};
const std::map<std::string, double> kPaperCross = {{"B", 0.91}, {"C", 0.53}};
constexpr double kPaperSpeedA = 315, kPaperSpeedInitial = 245;  // mm/s
constexpr int kPaperIterationsA = 8;

// A success rate over one or more evaluations (their trials pooled).
struct Rate {
  long successes = 0, trials = 0;
  // Captures whose ball lay under the chin (ground truth, docs/acquisition.md); absent from
  // evaluations written before the count existed.
  std::optional<long> under_chin = 0;
  double robot_seconds = 0;
  double value() const { return static_cast<double>(successes) / static_cast<double>(trials); }
  Interval ci() const { return wilson95(successes, trials); }
};

class Numbers {
 public:
  Numbers(const EvaluationPlan& p, const std::vector<ojson>& lines) : plan_(p), lines_(lines) {}
  const ojson& line(const std::string& role) const { return lines_.at(plan_.roles.at(role)); }
  bool has(const std::string& role) const { return plan_.roles.contains(role); }
  Rate rate(const std::vector<std::string>& roles) const {
    Rate r;
    for (const std::string& role : roles) {
      const ojson& l = line(role);
      r.successes += l["successes"].get<long>();
      r.trials += l["trials"].get<long>();
      if (r.under_chin && l.contains("captures_under_chin")) {
        *r.under_chin += l["captures_under_chin"].get<long>();
      } else {
        r.under_chin.reset();
      }
      r.robot_seconds += l["robot_seconds"].get<double>();
    }
    return r;
  }
  Rate rate(const std::string& role) const { return rate(std::vector<std::string>{role}); }

 private:
  const EvaluationPlan& plan_;
  const std::vector<ojson>& lines_;
};

std::string pct(double v) { return fmt_fixed(100 * v, 1) + "%"; }
std::string num(double v, int digits = 4) { return fmt_sig(v, digits); }
std::string ci_pct(const Interval& i) { return "[" + pct(i.lo) + ", " + pct(i.hi) + "]"; }
std::string hours(double seconds) {
  return num(seconds, 6) + " s (" + num(seconds / 3600, 3) + " h)";
}
ojson ci_json(const Interval& i) { return ojson::array({i.lo, i.hi}); }
ojson ci_json(const std::optional<Interval>& i) { return i ? ci_json(*i) : ojson(); }

std::vector<std::string> repeat_roles(const std::string& who, int repeats) {
  std::vector<std::string> roles;
  for (int k = 0; k < repeats; ++k) roles.push_back(who + "/A/r" + std::to_string(k));
  return roles;
}

// Mean and t-interval over the repeated evaluations (the paper's Fig. 5 bars at both ends).
struct Repeated {
  std::vector<double> rates;
  double mean = 0;
  std::optional<Interval> ci;
};
Repeated repeated(const Numbers& n, const std::vector<std::string>& roles) {
  Repeated r;
  for (const std::string& role : roles) r.rates.push_back(n.rate(role).value());
  r.mean = mean_of(r.rates);
  r.ci = t_interval95(r.rates);
  // A rate lies in [0, 1]; with few evaluations the t-interval would reach past either end.
  if (r.ci) {
    r.ci->lo = std::max(0.0, r.ci->lo);
    r.ci->hi = std::min(1.0, r.ci->hi);
  }
  return r;
}

std::vector<std::string> initial_roles(const std::string& g, int repeats) {
  return g == "A" ? repeat_roles("initial", repeats)
                  : std::vector<std::string>{"initial/" + g + "/r0"};
}
std::vector<std::string> best_roles(const std::string& g, int repeats) {
  return g == "A" ? repeat_roles("best", repeats) : std::vector<std::string>{"best/" + g + "/r0"};
}

struct Speed {
  double mean = 0, robot_seconds = 0;
  long traversals = 0, falls = 0;
  std::optional<Interval> ci;
};
Speed speed(const ojson& l) {
  Speed s;
  std::vector<double> v = l["speeds_mm_s"].get<std::vector<double>>();
  s.mean = l["speed_mm_s"].get<double>();
  s.traversals = static_cast<long>(v.size());
  s.falls = l["falls"].get<long>();
  s.robot_seconds = l["robot_seconds"].get<double>();
  s.ci = t_interval95(v);
  return s;
}

// What each layer was given to learn with, as its config says: "gait_A 15 iterations of 3 trials
// a policy, acquisition_A 6 iterations of 12 trials a policy".
std::string budgets(const ReproducePlan& plan) {
  std::vector<std::string> parts;
  for (const Layer& l : plan.experiment.layers) {
    const LearnBudget& b = l.config.budget;
    std::string text = l.name;
    if (b.iterations) text += " " + std::to_string(*b.iterations) + " iterations";
    if (b.trials)
      text += std::string(b.iterations ? " or " : " ") + std::to_string(*b.trials) + " trials";
    text += " of " + std::to_string(l.config.trials_per_policy) + " trial" +
            (l.config.trials_per_policy == 1 ? "" : "s") + " a policy";
    parts.push_back(text);
  }
  return join(parts, ", ");
}

// The first lines of report.md: what was learned, and how the learned gait and acquisition policy
// compare with the ones they started from on trials learning never saw.
std::string lead(const ReproducePlan& plan, const Numbers& n, const Speed& initial_speed) {
  const EvaluationSizes& s = plan.sizes;
  std::ostringstream md;
  const auto speed_text = [](const Speed& sp) {
    return num(sp.mean) + " mm/s" +
           (sp.ci ? " [" + num(sp.ci->lo) + ", " + num(sp.ci->hi) + "]" : std::string());
  };
  const auto rate_text = [](const Rate& r) {
    return pct(r.value()) + " " + ci_pct(r.ci()) + " of " + std::to_string(r.trials);
  };
  const auto apart = [](const std::optional<Interval>& a, const std::optional<Interval>& b) {
    if (!a || !b) return std::string("intervals not available");
    const bool overlap = a->hi >= b->lo && b->hi >= a->lo;
    return std::string(overlap ? "the 95% intervals overlap" : "the 95% intervals do not overlap");
  };
  md << "**In short.** Plan " << plan.file.filename().string() << " (stack "
     << plan.stack.filename().string() << ", run seed " << plan.experiment.seed << "): gait"
     << (plan.gaits.size() == 1 ? " " : "s ") << join(plan.gaits, ", ")
     << " learned from the hand-tuned gait, then ball acquisition learned walking on each ("
     << budgets(plan) << "). On fresh trials:\n\n";
  md << "- Gait speed (" << s.speed_traversals << " traversals each, 95% t-interval): initial "
     << speed_text(initial_speed);
  for (const std::string& g : plan.gaits) {
    const Speed sp = speed(n.line("speed/" + g));
    md << "; learned " << g << " " << speed_text(sp) << " (" << apart(initial_speed.ci, sp.ci)
       << ")";
  }
  md << ". Paper: about " << num(kPaperSpeedInitial) << " -> " << num(kPaperSpeedA)
     << " mm/s.\n";
  for (const std::string& g : plan.gaits) {
    const Rate init = n.rate(initial_roles(g, s.repeats));
    const Rate best = n.rate(best_roles(g, s.repeats));
    md << "- Ball acquisition on gait " << g << " (Wilson 95%): initial policy " << rate_text(init)
       << " -> learned " << rate_text(best) << " ("
       << apart(std::optional<Interval>(init.ci()), std::optional<Interval>(best.ci()))
       << "). Paper: " << pct(kPaperInitialSuccess.at(g)) << " -> " << pct(kPaperBest.at(g).success)
       << ".";
    if (init.under_chin && best.under_chin) {
      md << " Captures with the ball under the chin: " << *init.under_chin << " of "
         << init.successes << " and " << *best.under_chin << " of " << best.successes << ".";
    }
    md << "\n";
  }
  md << "- What each layer's learning spent (trials, robot time) is in its section below; the "
        "evaluations are in evaluations.jsonl.\n";
  return md.str();
}

}  // namespace

Plot fig5_plot(const ReproducePlan& plan, const EvaluationPlan& ev,
               const std::vector<ojson>& lines) {
  const Numbers n(ev, lines);
  Plot p;
  p.title = "Fig. 5, gait A: ball-acquisition success of each iteration's base policy";
  p.x_label = "iteration";
  p.y_label = "success rate";
  p.y_range = {0.0, 1.0};
  PlotSeries curve{
      "base policy, " + std::to_string(plan.sizes.curve_trials) + " fresh trials each (Wilson 95%)",
      {},
      true};
  for (const CurveStep& c : ev.curve) {
    const Rate r = n.rate(lines.at(c.evaluation)["id"].get<std::string>());
    const Interval i = r.ci();
    curve.points.push_back({static_cast<double>(c.iteration), r.value(), i.lo, i.hi});
  }
  p.series.push_back(curve);
  const double last = ev.curve.empty() ? 0 : static_cast<double>(ev.curve.back().iteration);
  PlotSeries ends{"initial and best: mean of " + std::to_string(plan.sizes.repeats) + " x " +
                      std::to_string(plan.sizes.repeat_trials) + " trials (t 95%)",
                  {},
                  false};
  for (const auto& [who, x] :
       {std::pair{std::string("initial"), 0.0}, std::pair{std::string("best"), last}}) {
    const Repeated r = repeated(n, repeat_roles(who, plan.sizes.repeats));
    PlotPoint pt{x, r.mean, std::nullopt, std::nullopt};
    if (r.ci) {
      pt.lo = r.ci->lo;
      pt.hi = r.ci->hi;
    }
    ends.points.push_back(pt);
  }
  p.series.push_back(ends);
  p.series.push_back({"paper (physical ERS-7): 26% -> 77% in 8 iterations",
                      {{0, kPaperInitialSuccess.at("A"), std::nullopt, std::nullopt},
                       {static_cast<double>(kPaperIterationsA), kPaperBest.at("A").success,
                        std::nullopt, std::nullopt}},
                      false});
  return p;
}

ReportExtras paper_report(const ReproducePlan& plan, const EvaluationPlan& ev,
                          const std::vector<ojson>& lines, const StackResults& results,
                          const std::string& fig5_svg) {
  const Numbers n(ev, lines);
  const EvaluationSizes& s = plan.sizes;
  const ParameterSpace& as = results.acquisition_space;
  const Speed initial_speed = speed(n.line("speed/initial"));
  ReportExtras x;
  ojson gaits = ojson::object();
  for (const std::string& g : plan.gaits) {
    const Speed sp = speed(n.line("speed/" + g));
    const Rate init = n.rate(initial_roles(g, s.repeats));
    const Rate best = n.rate(best_roles(g, s.repeats));
    ojson j;
    j["speed_mm_s"] = sp.mean;
    j["speed_ci95"] = ci_json(sp.ci);
    j["speed_traversals"] = sp.traversals;
    j["initial_speed_mm_s"] = initial_speed.mean;
    j["initial_policy_success"] = init.value();
    j["initial_policy_ci95"] = ci_json(init.ci());
    j["initial_policy_trials"] = init.trials;
    ojson best_policy = ojson::object();  // in the space's order, as Table III
    for (std::size_t i = 0; i < as.size(); ++i) {
      best_policy[as[i].name] = results.best.at(g)[static_cast<Eigen::Index>(i)];
    }
    j["best_policy"] = best_policy;
    j["best_success"] = best.value();
    j["best_ci95"] = ci_json(best.ci());
    j["best_trials"] = best.trials;
    if (g == "A") {
      ojson reps = ojson::object();
      for (const std::string who : {"initial", "best"}) {
        const Repeated r = repeated(n, repeat_roles(who, s.repeats));
        reps[who] = {{"rates", r.rates},
                     {"mean", r.mean},
                     {"ci95", ci_json(r.ci)},
                     {"trials_each", s.repeat_trials}};
      }
      j["repeats"] = reps;
      ojson curve = ojson::array();
      for (const CurveStep& c : ev.curve) {
        const Rate r = n.rate(lines.at(c.evaluation)["id"].get<std::string>());
        curve.push_back({{"iteration", c.iteration},
                         {"success", r.value()},
                         {"ci95", ci_json(r.ci())},
                         {"trials", r.trials},
                         {"learning_trials", c.learning_trials},
                         {"learning_robot_seconds", c.learning_robot_seconds}});
      }
      j["curve"] = curve;
    }
    gaits[g] = j;
  }
  std::vector<std::string> others;  // the gaits beside A: Table IV's
  for (const std::string& g : plan.gaits) {
    if (g != "A") others.push_back(g);
  }
  ojson cross = ojson::array();
  for (const std::string& g : others) {
    const Rate r = n.rate("cross/A/" + g);
    cross.push_back({{"policy_from", "A"},
                     {"gait", g},
                     {"success", r.value()},
                     {"ci95", ci_json(r.ci())},
                     {"trials", r.trials},
                     {"native_success", n.rate("best/" + g + "/r0").value()}});
  }
  x.json["gaits"] = gaits;
  x.json["cross_gait"] = cross;
  x.lead = lead(plan, n, initial_speed);

  std::ostringstream md;
  md << "## Reproduction of Fidelman & Stone (2004)\n\n"
     << "`laylearn reproduce` (docs/reproduce.md): the stack of " << plan.stack.filename().string()
     << " learned " << (plan.gaits.size() == 1 ? std::string("once") : std::to_string(plan.gaits.size()) + " times")
     << " (gaits " << join(plan.gaits, ", ") << ": layers `gait_X` and `acquisition_X`, seeded from "
        "run seed "
     << plan.experiment.seed
     << " and the layer names), then fresh evaluations seeded from `Seed(S).child(\"reproduce\")`, "
        "none of which learning saw (evaluations.jsonl). \"Best\" policy = the acquisition layer's "
        "learned result (result.yaml). Success rates with Wilson 95% intervals over the trials "
        "behind them; paper numbers are the physical ERS-7's (facts section 4). Robot time is "
        "simulated time.\n\n";

  md << "### Gait speeds (fresh traversals)\n\n"
     << "| gait | speed (mm/s) | 95% t-interval | traversals | falls | robot time | paper |\n"
     << "|---|---|---|---|---|---|---|\n";
  const auto speed_row = [&](const std::string& name, const Speed& sp, const std::string& paper) {
    md << "| " << name << " | " << num(sp.mean) << " | "
       << (sp.ci ? "[" + num(sp.ci->lo) + ", " + num(sp.ci->hi) + "]" : std::string("-")) << " | "
       << sp.traversals << " | " << sp.falls << " | " << hours(sp.robot_seconds) << " | " << paper
       << " |\n";
  };
  speed_row("initial (hand-tuned)", initial_speed, "about " + num(kPaperSpeedInitial) + " mm/s");
  for (const std::string& g : plan.gaits) {
    speed_row("learned " + g, speed(n.line("speed/" + g)),
              g == "A" ? "about " + num(kPaperSpeedA) + " mm/s" : std::string("not reported"));
  }

  md << "\n### Table III: initial and best acquisition policy per gait\n\n| gait | policy |";
  for (const Dimension& d : as.dimensions()) md << " " << markdown_text(d.name) << " |";
  md << " success | Wilson 95% | trials | robot time | paper success |\n|---|---|";
  for (std::size_t i = 0; i < as.size(); ++i) md << "---|";
  md << "---|---|---|---|---|\n";
  const auto policy_cells = [&](const Policy& p) {
    for (std::size_t i = 0; i < as.size(); ++i)
      md << " " << num(p[static_cast<Eigen::Index>(i)]) << " |";
  };
  for (const std::string& g : plan.gaits) {
    const Rate init = n.rate(initial_roles(g, s.repeats));
    const Rate best = n.rate(best_roles(g, s.repeats));
    md << "| " << g << " | initial |";
    policy_cells(as.initial());
    md << " **" << pct(init.value()) << "** | " << ci_pct(init.ci()) << " | " << init.trials
       << " | " << hours(init.robot_seconds) << " | " << pct(kPaperInitialSuccess.at(g)) << " |\n";
    md << "| " << g << " | best (learned) |";
    policy_cells(results.best.at(g));
    md << " **" << pct(best.value()) << "** | " << ci_pct(best.ci()) << " | " << best.trials
       << " | " << hours(best.robot_seconds) << " | " << pct(kPaperBest.at(g).success) << " |\n";
    md << "| " << g << " | paper's best |";
    for (double v : kPaperBest.at(g).values) md << " " << num(v) << " |";
    md << " | | | | " << pct(kPaperBest.at(g).success) << " |\n";
  }
  md << "\nGait A's rows pool " << s.repeats << " evaluations of " << s.repeat_trials
     << " trials (the paper: 500 trials for gait A, 100 for B and C); gaits B and C: "
     << s.table_trials
     << " trials each. Every row of a gait shares its trial set(s): the same "
        "starting placements.\n";

  md << "\n### Table IV: gait A's best policy on the other gaits\n\n";
  if (others.empty()) md << "Not measured: this plan learns gait A only (`gaits: [A]`).\n";
  if (!others.empty())
    md
     << "| gait | A's best policy | Wilson 95% | trials | robot time | native best policy | paper: "
        "A's best | paper: native |\n|---|---|---|---|---|---|---|---|\n";
  for (const std::string& g : others) {
    const Rate r = n.rate("cross/A/" + g);
    const Rate native = n.rate("best/" + g + "/r0");
    md << "| " << g << " | **" << pct(r.value()) << "** | " << ci_pct(r.ci()) << " | " << r.trials
       << " | " << hours(r.robot_seconds) << " | " << pct(native.value()) << " "
       << ci_pct(native.ci()) << " (" << native.trials << " trials) | " << pct(kPaperCross.at(g))
       << " | " << pct(kPaperBest.at(g).success) << " |\n";
  }

  md << "\n### Fig. 5: gait A's learning curve\n\n";
  if (!fig5_svg.empty()) md << "![Fig. 5, gait A](" << fig5_svg << ")\n\n";
  md << "Each iteration's base policy (from layers/acquisition_A/iterations.jsonl; the last point "
        "is the learned policy) on "
     << s.curve_trials
     << " fresh trials of trial set 0. Learning trials and robot time: what learning had spent "
        "before that policy.\n\n"
     << "| iteration | learning trials | learning robot time | success | Wilson 95% | trials | "
        "robot time |\n|---|---|---|---|---|---|---|\n";
  for (const CurveStep& c : ev.curve) {
    const Rate r = n.rate(lines.at(c.evaluation)["id"].get<std::string>());
    md << "| " << c.iteration << " | " << c.learning_trials << " | "
       << hours(c.learning_robot_seconds) << " | " << pct(r.value()) << " | " << ci_pct(r.ci())
       << " | " << r.trials << " | " << hours(r.robot_seconds) << " |\n";
  }
  md << "\nThe end points as the paper gives them (mean of " << s.repeats << " evaluations of "
     << s.repeat_trials << " trials, 95% t-interval over the " << s.repeats << "):\n\n"
     << "| policy | mean | 95% t-interval | rates | paper |\n|---|---|---|---|---|\n";
  for (const std::string who : {"initial", "best"}) {
    const Repeated r = repeated(n, repeat_roles(who, s.repeats));
    std::string rates;
    for (double v : r.rates) rates += (rates.empty() ? "" : ", ") + pct(v);
    md << "| " << who << " | **" << pct(r.mean) << "** | " << (r.ci ? ci_pct(*r.ci) : "-") << " | "
       << rates << " | "
       << (who == "initial"
               ? pct(kPaperInitialSuccess.at("A"))
               : pct(kPaperBest.at("A").success) + " after " + std::to_string(kPaperIterationsA) +
                     " iterations (768 trials, about 3 h)")
       << " |\n";
  }
  const CurveStep& end = ev.curve.back();
  md << "\nLearning on gait A: " << end.iteration << " iterations, " << end.learning_trials
     << " trials, " << hours(end.learning_robot_seconds) << " of robot time.\n";
  x.markdown = md.str();
  return x;
}

}  // namespace laylearn
