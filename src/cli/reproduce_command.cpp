// laylearn reproduce --out DIR [--quick | --plan FILE] [--robots R] [--seed S] [--resume]
//                   [--backend threads|command|mpi ...]
#include <iostream>
#include <optional>
#include <string>

#include "cli/backend_options.hpp"
#include "cli/commands.hpp"
#include "cli/live_option.hpp"
#include "cli/shared_options.hpp"
#include "reproduce/plan.hpp"
#include "reproduce/reproduction.hpp"

namespace laylearn::cli {

void add_reproduce_command(CLI::App& app) {
  auto* cmd = app.add_subcommand(
      "reproduce",
      "Fidelman & Stone (2004) end to end: gaits A, B, C each learned with acquisition on top, "
      "then Tables III and IV and Fig. 5 on fresh trials, beside the paper (docs/reproduce.md)");
  struct Options {
    std::string plan;
    bool quick = false;
    RunFlags run;
    LiveFlags live;
  };
  auto opt = std::make_shared<Options>();
  add_run_flags(*cmd, opt->run,
                {.out = "The run directory to create (or, with --resume, continue)",
                 .kept = "reproduction",
                 .seed = "The run seed (overrides the stack file's `seed`)",
                 .robots = "Robots evaluating in parallel (changes no result)"});
  auto* quick = cmd->add_flag("--quick", opt->quick,
                              "The demonstration plan configs/reproduce-quick.yaml (minutes)");
  cmd->add_option("--plan", opt->plan, "A plan file (default: configs/reproduce.yaml)")
      ->excludes(quick);
  add_live_flags(cmd, opt->live, "DIR/");
  cmd->callback([opt] {
    // Under mpirun every rank runs this command: rank 0 reproduces, the others are robots.
    bool served = false;
    const std::unique_ptr<MpiSession> mpi = start_mpi(served);
    if (served) return;
    ReproduceRequest r;
    r.plan = !opt->plan.empty() ? std::filesystem::path(opt->plan)
                                : (opt->quick ? quick_plan_path() : full_plan_path());
    r.out = opt->run.out;
    r.seed = opt->run.seed;
    r.robots = opt->run.robots;
    r.resume = opt->run.resume;
    r.backend = opt->run.backend;
    LiveViewOptions live{.page = std::filesystem::path(opt->run.out) / "live.html",
                         .title = "laylearn reproduce " + r.plan.string(),
                         .note =
                             "After the stack has learned, the fresh evaluations of Tables "
                             "III and IV and Fig. 5 run: their progress (evaluations a-b/n) "
                             "is on the terminal only.",
                         .runs = {},
                         .trace = false,
                         .refresh_seconds = 5};
    if (opt->live.live || opt->live.trace) {
      for (const Layer& l : read_reproduce_plan(r.plan, r.seed, r.robots).experiment.layers) {
        live.runs.push_back({std::filesystem::path(opt->run.out) / "layers" / l.name, l.name});
      }
    }
    with_live_view(opt->live, std::move(live),
                   [&](std::ostream& progress, LearningObserver* observer) {
                     const ReproduceSummary s = run_reproduction(r, progress, observer);
                     std::cout << "report: " << s.report.string() << std::endl;
                   });
  });
}

}  // namespace laylearn::cli
