// laylearn run CONFIG --out DIR [--seed S] [--robots R] [--resume [--no-relearn]]
#include <iostream>
#include <optional>
#include <string>

#include "cli/backend_options.hpp"
#include "cli/commands.hpp"
#include "cli/live_option.hpp"
#include "cli/shared_options.hpp"
#include "layered/stack.hpp"
#include "report/report.hpp"

namespace laylearn::cli {

void add_run_command(CLI::App& app) {
  auto* cmd = app.add_subcommand(
      "run",
      "Learn a stack of layers bottom-up, each frozen and handed to the layers that use it, then "
      "write the report (docs/layered-learning.md)");
  struct Options {
    std::string config;
    RunFlags run;
    bool no_relearn = false;
    LiveFlags live;
  };
  auto opt = std::make_shared<Options>();
  cmd->add_option("CONFIG", opt->config,
                  "The experiment file (YAML). An experiment naming backend.command is code: its "
                  "command is run through /bin/sh (printed first)")
      ->required();
  add_run_flags(*cmd, opt->run,
                {.out = "The stack directory to create (or, with --resume, continue)",
                 .kept = "stack",
                 .seed = "The run seed (overrides the experiment's `seed`)"});
  cmd->add_flag("--no-relearn", opt->no_relearn,
                "With --resume: refuse an experiment that changed instead of re-learning the "
                "layers it makes stale (a changed layer and every layer above it)");
  add_live_flags(cmd, opt->live, "DIR/");
  cmd->callback([opt] {
    // Under mpirun every rank runs this command: rank 0 learns, the others are robots.
    bool served = false;
    const std::unique_ptr<MpiSession> mpi = start_mpi(served);
    if (served) return;
    const Experiment e = read_experiment(StackRequest{.config = opt->config,
                                                      .out = opt->run.out,
                                                      .seed = opt->run.seed,
                                                      .robots = opt->run.robots,
                                                      .resume = opt->run.resume,
                                                      .backend = opt->run.backend});
    LiveViewOptions live{.page = std::filesystem::path(opt->run.out) / "live.html",
                         .title = "laylearn run " + opt->config,
                         .note = {},
                         .runs = {},
                         .trace = false,
                         .refresh_seconds = 5};
    for (const Layer& l : e.layers) {
      live.runs.push_back({std::filesystem::path(opt->run.out) / "layers" / l.name, l.name});
    }
    with_live_view(opt->live, std::move(live),
                   [&](std::ostream& progress, LearningObserver* observer) {
                     const StackSummary s =
                         run_stack(e, opt->run.out,
                                   {.resume = opt->run.resume, .relearn_stale = !opt->no_relearn},
                                   progress, observer);
                     const ReportFiles r = write_report(s.dir, progress);
                     std::cout << "learned " << s.layers.size()
                               << " layers; report: " << r.markdown.string() << std::endl;
                   });
  });
}

}  // namespace laylearn::cli
