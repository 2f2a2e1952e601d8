// laylearn learn CONFIG --out DIR [--seed S] [--robots R] [--gait FILE] [--resume] [--backend B ...]
#include <iostream>
#include <optional>
#include <string>

#include "cli/backend_options.hpp"
#include "cli/commands.hpp"
#include "cli/live_option.hpp"
#include "cli/shared_options.hpp"
#include "core/errors.hpp"
#include "core/format.hpp"
#include "runs/learning_run.hpp"

namespace laylearn::cli {

void add_learn_command(CLI::App& app) {
  auto* cmd = app.add_subcommand(
      "learn",
      "Learn one layer's policy: the config names the task, parameter space, learner, "
      "trials per policy and budget (docs/configs.md)");
  struct Options {
    std::string config;
    RunFlags run;
    std::optional<std::string> gait;
    LiveFlags live;
  };
  auto opt = std::make_shared<Options>();
  cmd->add_option("CONFIG", opt->config,
                  "The learn config (YAML). A config naming backend.command is code: learn runs "
                  "that command through /bin/sh (it prints it first)")
      ->required();
  add_run_flags(*cmd, opt->run,
                {.out = "The run directory to create (or, with --resume, continue)",
                 .kept = "run",
                 .seed = "The run seed (overrides the config's `seed`)"});
  cmd->add_option("--gait", opt->gait,
                  "The gait file the task walks on (overrides the task's `gait`; for tasks that "
                  "have one, such as ball_acquisition)");
  add_live_flags(cmd, opt->live, "DIR/");
  cmd->callback([opt] {
    LearnRequest request{.config = opt->config,
                         .out = opt->run.out,
                         .seed = opt->run.seed,
                         .robots = opt->run.robots,
                         .resume = opt->run.resume,
                         .backend = opt->run.backend,
                         .gait = opt->gait};
    // Under mpirun every rank runs this command: rank 0 learns, the others are robots.
    bool served = false;
    const std::unique_ptr<MpiSession> mpi = start_mpi(served);
    if (served) return;
    LearnSummary s;
    with_live_view(opt->live,
                   {.page = std::filesystem::path(opt->run.out) / "live.html",
                    .title = "laylearn learn " + opt->config,
                    .note = {},
                    .runs = {},
                    .trace = false,
                    .refresh_seconds = 5},
                   [&](std::ostream& progress, LearningObserver* observer) {
                     s = run_learning(request, progress, observer);
                   });
    std::cout << "learned in " << s.iterations << " iterations, " << s.trials << " trials, "
              << fmt_num(s.robot_seconds) << " s of robot time: score " << fmt_sig(s.score, 4)
              << " (" << s.score_unit << ") -> " << s.result_file.string() << std::endl;
  });
}

}  // namespace laylearn::cli
