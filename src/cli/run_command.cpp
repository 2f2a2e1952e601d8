// laylearn run CONFIG --out DIR [--seed S] [--robots R] [--resume [--no-relearn]]
#include <iostream>
#include <optional>
#include <string>

#include "cli/backend_options.hpp"
#include "cli/commands.hpp"
#include "cli/live_option.hpp"
#include "cli/seed_option.hpp"
#include "layered/stack.hpp"
#include "report/report.hpp"

namespace laylearn::cli {

void add_run_command(CLI::App& app) {
  auto* cmd = app.add_subcommand(
      "run",
      "Learn a stack of layers bottom-up, each frozen and handed to the layers that use it, then "
      "write the report (docs/layered-learning.md)");
  struct Options {
    std::string config, out;
    std::optional<std::uint64_t> seed;
    std::optional<int> robots;
    bool resume = false;
    bool no_relearn = false;
    BackendOverride backend;
    LiveFlags live;
  };
  auto opt = std::make_shared<Options>();
  cmd->add_option("CONFIG", opt->config,
                  "The experiment file (YAML). An experiment naming backend.command is code: its "
                  "command is run through /bin/sh (printed first)")
      ->required();
  cmd->add_option("--out", opt->out, "The stack directory to create (or, with --resume, continue)")
      ->required();
  cmd->add_option("--seed", opt->seed, "The run seed (overrides the experiment's `seed`)")
      ->check(seed_range());
  cmd->add_option("--robots", opt->robots, "Robots evaluating in parallel (overrides `robots`)")
      ->check(robots_range());
  cmd->add_flag("--resume", opt->resume, "Continue the interrupted stack in --out");
  cmd->add_flag("--no-relearn", opt->no_relearn,
                "With --resume: refuse an experiment that changed instead of re-learning the "
                "layers it makes stale (a changed layer and every layer above it)");
  add_backend_options(*cmd, opt->backend);
  add_live_flags(cmd, opt->live, "DIR/");
  cmd->callback([opt] {
    // Under mpirun every rank runs this command: rank 0 learns, the others are robots.
    bool served = false;
    const std::unique_ptr<MpiSession> mpi = start_mpi(served);
    if (served) return;
    const Experiment e = read_experiment(StackRequest{.config = opt->config,
                                                      .out = opt->out,
                                                      .seed = opt->seed,
                                                      .robots = opt->robots,
                                                      .resume = opt->resume,
                                                      .backend = opt->backend});
    LiveViewOptions live{.page = std::filesystem::path(opt->out) / "live.html",
                         .title = "laylearn run " + opt->config,
                         .note = {},
                         .runs = {},
                         .trace = false,
                         .refresh_seconds = 5};
    for (const Layer& l : e.layers) {
      live.runs.push_back({std::filesystem::path(opt->out) / "layers" / l.name, l.name});
    }
    with_live_view(opt->live, std::move(live),
                   [&](std::ostream& progress, LearningObserver* observer) {
                     const StackSummary s =
                         run_stack(e, opt->out,
                                   {.resume = opt->resume, .relearn_stale = !opt->no_relearn},
                                   progress, observer);
                     const ReportFiles r = write_report(s.dir, progress);
                     std::cout << "learned " << s.layers.size()
                               << " layers; report: " << r.markdown.string() << std::endl;
                   });
  });
}

}  // namespace laylearn::cli
