// laylearn learn CONFIG --out DIR [--seed S] [--robots R] [--gait FILE] [--resume] [--backend B ...]
#include <iostream>
#include <optional>
#include <string>

#include "cli/backend_options.hpp"
#include "cli/commands.hpp"
#include "cli/live_option.hpp"
#include "cli/seed_option.hpp"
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
    std::string config, out;
    std::optional<std::uint64_t> seed;
    std::optional<int> robots;
    std::optional<std::string> gait;
    bool resume = false;
    BackendOverride backend;
    LiveFlags live;
  };
  auto opt = std::make_shared<Options>();
  cmd->add_option("CONFIG", opt->config,
                  "The learn config (YAML). A config naming backend.command is code: learn runs "
                  "that command through /bin/sh (it prints it first)")
      ->required();
  cmd->add_option("--out", opt->out, "The run directory to create (or, with --resume, continue)")
      ->required();
  cmd->add_option("--seed", opt->seed, "The run seed (overrides the config's `seed`)")
      ->check(seed_range());
  cmd->add_option("--robots", opt->robots, "Robots evaluating in parallel (overrides `robots`)")
      ->check(robots_range());
  cmd->add_option("--gait", opt->gait,
                  "The gait file the task walks on (overrides the task's `gait`; for tasks that "
                  "have one, such as ball_acquisition)");
  cmd->add_flag("--resume", opt->resume, "Continue the interrupted run in --out");
  add_backend_options(*cmd, opt->backend);
  add_live_flags(cmd, opt->live, "DIR/");
  cmd->callback([opt] {
    LearnRequest request{.config = opt->config,
                         .out = opt->out,
                         .seed = opt->seed,
                         .robots = opt->robots,
                         .resume = opt->resume,
                         .backend = opt->backend,
                         .gait = opt->gait};
    // Under mpirun every rank runs this command: rank 0 learns, the others are robots.
    bool served = false;
    const std::unique_ptr<MpiSession> mpi = start_mpi(served);
    if (served) return;
    LearnSummary s;
    with_live_view(opt->live,
                   {.page = std::filesystem::path(opt->out) / "live.html",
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
