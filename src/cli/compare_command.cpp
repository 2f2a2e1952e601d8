// laylearn compare CONFIG --learners LIST --seeds N --out DIR [--budget-trials T] [--robots R]
//                  [--final-trials F] [--curve-trials C] [--learners-config FILE] [--resume]
#include <iostream>
#include <optional>
#include <string>

#include "cli/backend_options.hpp"
#include "cli/commands.hpp"
#include "cli/live_option.hpp"
#include "cli/shared_options.hpp"
#include "compare/comparison.hpp"

namespace laylearn::cli {

void add_compare_command(CLI::App& app) {
  auto* cmd = app.add_subcommand(
      "compare",
      "Compare learners on one layer: the same trial budget and seeds for each, final scores on "
      "the same fresh trials, curves, intervals (docs/comparison.md)");
  struct Options {
    std::string config, learners, learners_config;
    int seeds = 0;
    std::optional<std::int64_t> budget_trials;
    std::optional<int> final_trials, curve_trials, measure_blocks;
    RunFlags run;
    LiveFlags live;
  };
  auto opt = std::make_shared<Options>();
  cmd->add_option("CONFIG", opt->config,
                  "The learn config of the layer (YAML). A config naming backend.command is code: "
                  "its command is run through /bin/sh (printed first)")
      ->required();
  cmd->add_option("--learners", opt->learners,
                  "Learners to compare, comma-separated (e.g. policy_gradient,cmaes)")
      ->required();
  cmd->add_option("--seeds", opt->seeds, "Runs per learner, seeds 1..N")->required();
  add_run_flags(*cmd, opt->run,
                {.out = "The comparison directory to create (or, with --resume, continue)",
                 .kept = "comparison",
                 .seed = {}});
  cmd->add_option("--budget-trials", opt->budget_trials,
                  "Learning trials per run (default: the config's budget.trials)");
  cmd->add_option("--final-trials", opt->final_trials,
                  "Fresh trials scoring each final recommendation (default: `final_trials`)");
  cmd->add_option("--curve-trials", opt->curve_trials,
                  "Fresh trials scoring each point of the curves (default: --final-trials)");
  cmd->add_option("--measure-blocks", opt->measure_blocks,
                  "Run each measurement's fresh trials as evaluations of B trials, each "
                  "starting afresh (default: one evaluation of them all)");
  cmd->add_option("--learners-config", opt->learners_config,
                  "A YAML list of learner settings ({name: LEARNER, ...}), used for those named");
  add_live_flags(cmd, opt->live, "DIR/");
  cmd->callback([opt] {
    CompareRequest request{.config = opt->config,
                           .learners = split_learner_list(opt->learners),
                           .seeds = opt->seeds,
                           .out = opt->run.out,
                           .budget_trials = opt->budget_trials,
                           .robots = opt->run.robots,
                           .final_trials = opt->final_trials,
                           .curve_trials = opt->curve_trials,
                           .measure_blocks = opt->measure_blocks,
                           .learners_config = std::nullopt,
                           .resume = opt->run.resume,
                           .backend = opt->run.backend};
    if (!opt->learners_config.empty()) request.learners_config = opt->learners_config;
    // Under mpirun every rank runs this command: rank 0 compares, the others are robots.
    bool served = false;
    const std::unique_ptr<MpiSession> mpi = start_mpi(served);
    if (served) return;
    LiveViewOptions live{.page = std::filesystem::path(opt->run.out) / "live.html",
                         .title = "laylearn compare " + opt->config,
                         .note =
                             "Each finished run is then measured on fresh trials "
                             "(comparison.md is rewritten as each learner finishes).",
                         .runs = {},
                         .trace = false,
                         .refresh_seconds = 5};
    // The runs' folders as comparison.hpp names them: runs/<learner>/seed-<k>.
    for (const std::string& l : request.learners) {
      for (int seed = 1; seed <= request.seeds; ++seed) {
        live.runs.push_back(
            {std::filesystem::path(opt->run.out) / "runs" / l / ("seed-" + std::to_string(seed)),
             l + " seed " + std::to_string(seed)});
      }
    }
    with_live_view(opt->live, std::move(live),
                   [&](std::ostream& progress, LearningObserver* observer) {
                     const ComparisonFiles files = run_comparison(request, progress, observer);
                     std::cout << "compared " << request.learners.size() << " learners x "
                               << request.seeds << " seeds -> " << files.markdown.string() << ", "
                               << files.json.string() << ", " << files.svg.string() << std::endl;
                   });
  });
}

}  // namespace laylearn::cli
