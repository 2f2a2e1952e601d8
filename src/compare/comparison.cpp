#include "compare/comparison.hpp"

#include <fstream>
#include <memory>
#include <optional>
#include <sstream>
#include <streambuf>
#include <string>

#include "compare/comparison_measure.hpp"
#include "compare/comparison_plot.hpp"
#include "compare/comparison_report.hpp"
#include "core/atomic_file.hpp"
#include "core/config_node.hpp"
#include "core/errors.hpp"
#include "core/output_directory.hpp"
#include "eval/measurement.hpp"
#include "report/gnuplot.hpp"
#include "runs/learning_observer.hpp"
#include "runs/learning_run.hpp"
#include "tasks/task_registry.hpp"

namespace laylearn {
namespace fs = std::filesystem;
namespace {

// The comparison's own robots, on the config's backend, made when the first measurement needs
// them (while a run learns, only its own robots exist).
class LazyEvaluator {
 public:
  LazyEvaluator(const Task& task, const LearnConfig& config, std::ostream& notes)
      : task_(task), config_(config), notes_(notes) {}
  Evaluator& get() {
    if (!robots_) {
      robots_.emplace(task_, config_.backend, config_.task, config_.dir(), config_.robots,
                      &notes_);
    }
    return *robots_->evaluator;
  }

 private:
  const Task& task_;
  const LearnConfig& config_;
  std::ostream& notes_;
  std::optional<MeasuringRobots> robots_;
};

// Puts "[learner seed k/N, run r/R] " before every line written through it.
class PrefixedBuf final : public std::streambuf {
 public:
  PrefixedBuf(std::ostream& out, std::string prefix) : out_(out), prefix_(std::move(prefix)) {}

 protected:
  int overflow(int c) override {
    if (c == traits_type::eof()) return traits_type::not_eof(c);
    if (at_line_start_) out_ << prefix_;
    out_.put(static_cast<char>(c));
    at_line_start_ = c == '\n';
    return c;
  }
  int sync() override {
    out_.flush();
    return 0;
  }

 private:
  std::ostream& out_;
  std::string prefix_;
  bool at_line_start_ = true;
};

fs::path plan_file(const fs::path& out) { return out / "comparison-plan.yaml"; }
fs::path run_dir(const fs::path& out, const std::string& learner, int seed) {
  return out / "runs" / learner / ("seed-" + std::to_string(seed));
}
fs::path measure_file(const fs::path& out, const std::string& name, int seed) {
  return out / "measures" / name / ("seed-" + std::to_string(seed) + ".json");
}

void check_output_directory(const CompareRequest& r, const ComparePlan& plan) {
  if (r.resume) {
    check_resume_directory(r.out, "comparison", plan_file(r.out));
    const ConfigNode saved = ConfigNode::load_file(plan_file(r.out).string());
    const std::string difference = first_config_difference(saved.yaml(), plan.to_yaml());
    if (!difference.empty()) {
      throw InputError(plan_file(r.out).string(), difference,
                       "the same value as the comparison asked for now (a resumed comparison "
                       "keeps its config, learners, seeds and budgets)",
                       "a different value");
    }
    return;
  }
  check_new_output_directory(r.out, "comparison", {plan_file(r.out)});
}

std::string read_text(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// The finished run of (learner, seed): run, resumed or left as it is, then measured once.
FreshTrials fresh_trials(const ComparePlan& plan, int seed) {
  return {fresh_trials_seed(static_cast<std::uint64_t>(seed), plan.base.layer),
          plan.measure_block_trials};
}

// The finished run of (learner, seed), the `run`-th of the comparison's runs (from 1).
RunMeasure finished_run(const ComparePlan& plan, const Task& task, std::size_t l, int seed,
                        std::size_t run, const fs::path& out, LazyEvaluator& evaluator,
                        std::ostream& progress, LearningObserver* observer) {
  const std::string& name = plan.learners[l];
  const RunDirectory dir{run_dir(out, name, seed)};
  const fs::path measured = measure_file(out, name, seed);
  const std::size_t runs = plan.learners.size() * static_cast<std::size_t>(plan.seeds);
  PrefixedBuf buf(progress, "[" + name + " seed " + std::to_string(seed) + "/" +
                                std::to_string(plan.seeds) + ", run " + std::to_string(run) + "/" +
                                std::to_string(runs) + "] ");
  std::ostream prefixed(&buf);
  if (fs::exists(measured)) {
    prefixed << "finished earlier, measured: " << dir.root.string() << std::endl;
    return RunMeasure::from_json(nlohmann::json::parse(read_text(measured)));
  }
  if (fs::exists(dir.result())) {
    prefixed << "finished earlier: " << dir.root.string() << std::endl;
  } else {
    // A run killed before its first checkpoint did nothing yet: it starts afresh.
    const bool started = fs::exists(dir.checkpoint());
    if (!started) fs::remove_all(dir.root);
    prefixed << (started ? "resuming " : "learning in ") << dir.root.string() << std::endl;
    run_learning(plan.run_config(l, seed), dir.root, started, prefixed,
                 {.pool = nullptr, .observer = observer, .label = {}});
  }
  RunMeasure m = measure_run(dir, plan.base.space, task, evaluator.get(), fresh_trials(plan, seed),
                             plan.curve_trials, plan.base.final_trials);
  prefixed << "final score " << m.final_score << "; curve of " << m.curve.size()
           << " recommendations measured" << std::endl;
  fs::create_directories(measured.parent_path());
  write_file_atomically(measured, m.to_json().dump() + "\n");
  return m;
}

double initial_score(const ComparePlan& plan, const Task& task, int seed, const fs::path& out,
                     LazyEvaluator& evaluator, std::ostream& progress) {
  const fs::path measured = measure_file(out, "initial-policy", seed);
  if (fs::exists(measured)) {
    return nlohmann::json::parse(read_text(measured)).at("score").get<double>();
  }
  progress << "[initial policy seed " << seed << "/" << plan.seeds << "] measuring on "
           << plan.base.final_trials << " fresh trials" << std::endl;
  const double score = fresh_score(task, evaluator.get(), plan.base.space.initial(),
                                   plan.base.final_trials, fresh_trials(plan, seed));
  fs::create_directories(measured.parent_path());
  write_file_atomically(measured, nlohmann::json{{"score", score}}.dump() + "\n");
  progress << "[initial policy seed " << seed << "/" << plan.seeds << "] score " << score
           << std::endl;
  return score;
}

}  // namespace

ComparisonFiles run_comparison(const CompareRequest& r, std::ostream& progress,
                               LearningObserver* observer) {
  // Everything is read and checked before the output directory is touched.
  const ComparePlan plan = make_compare_plan(r);
  check_output_directory(r, plan);
  if (observer != nullptr) {
    std::vector<LearnConfig> configs;
    for (std::size_t l = 0; l < plan.learners.size(); ++l) {
      for (int seed = 1; seed <= plan.seeds; ++seed) configs.push_back(plan.run_config(l, seed));
    }
    std::vector<const LearnConfig*> runs;
    for (const LearnConfig& c : configs) runs.push_back(&c);
    observer->check(runs);
  }
  const fs::path gnuplot = gnuplot_program();  // checked before any work
  const std::unique_ptr<Task> task = make_task(plan.base.task, plan.base.space, plan.base.dir());

  if (!r.resume) {
    fs::create_directories(r.out);
    write_file_atomically(plan_file(r.out), to_yaml_text(plan.to_yaml()));
  }
  LazyEvaluator evaluator(*task, plan.base, progress);

  ComparisonInput in{.config = r.config.string(),
                     .layer = plan.base.layer,
                     .task = task->name(),
                     .score_unit = task->score_unit(),
                     .budget_trials = plan.budget_trials,
                     .trials_per_policy = plan.base.trials_per_policy,
                     .final_trials = plan.base.final_trials,
                     .curve_trials = plan.curve_trials,
                     .measure_block_trials = plan.measure_block_trials,
                     .initial_scores = {},
                     .learners = {},
                     .learners_to_run = {},
                     // The score is the mean of the trials' values, so it lies in their range.
                     .score_range = task->trial_value_range()};
  const ComparisonFiles files{r.out / "comparison.json", r.out / "comparison.md",
                              r.out / "comparison.svg"};
  // The files are written as each learner finishes, partial until the last one has: a long
  // comparison shows its table as it goes. The initial policy is measured (once, kept in
  // measures/) when the first table is due.
  for (std::size_t l = 0; l < plan.learners.size(); ++l) {
    LearnerOutcome outcome{plan.learners[l], plan.learner_settings[l], {}};
    for (int seed = 1; seed <= plan.seeds; ++seed) {
      const std::size_t run = l * static_cast<std::size_t>(plan.seeds) +
                              static_cast<std::size_t>(seed);
      outcome.runs.push_back(
          finished_run(plan, *task, l, seed, run, r.out, evaluator, progress, observer));
    }
    in.learners.push_back(std::move(outcome));
    if (in.initial_scores.empty()) {
      for (int seed = 1; seed <= plan.seeds; ++seed) {
        in.initial_scores.push_back(initial_score(plan, *task, seed, r.out, evaluator, progress));
      }
    }
    in.learners_to_run.assign(plan.learners.begin() + static_cast<std::ptrdiff_t>(l) + 1,
                              plan.learners.end());
    const nlohmann::ordered_json c = comparison_json(in);
    write_file_atomically(files.json, c.dump(2) + "\n");
    write_file_atomically(files.markdown, comparison_markdown(c));
    plot_comparison(c, r.out / "plot", files.svg, gnuplot);
    progress << (in.learners_to_run.empty()
                     ? std::string("comparison written: ")
                     : "partial comparison written (" + std::to_string(l + 1) + " of " +
                           std::to_string(plan.learners.size()) + " learners): ")
             << files.json.string() << ", " << files.markdown.string() << ", " << files.svg.string()
             << std::endl;
  }
  return files;
}

}  // namespace laylearn
