// laylearn learn CONFIG --out DIR [--seed S] [--robots R] [--gait FILE] [--resume]
#include <iomanip>
#include <iostream>
#include <optional>
#include <string>

#include "cli/commands.hpp"
#include "core/errors.hpp"
#include "core/format.hpp"
#include "layered/learning_run.hpp"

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
  };
  auto opt = std::make_shared<Options>();
  cmd->add_option("CONFIG", opt->config, "The learn config (YAML)")->required();
  cmd->add_option("--out", opt->out, "The run directory to create (or, with --resume, continue)")
      ->required();
  cmd->add_option("--seed", opt->seed, "The run seed (overrides the config's `seed`)");
  cmd->add_option("--robots", opt->robots, "Robots evaluating in parallel (overrides `robots`)")
      ->check(CLI::Range(1, 1024));
  cmd->add_option("--gait", opt->gait,
                  "The gait file the task walks on (overrides the task's `gait`; for tasks that "
                  "have one, such as ball_acquisition)");
  cmd->add_flag("--resume", opt->resume, "Continue the interrupted run in --out");
  cmd->callback([opt] {
    LearnRequest request{.config = opt->config,
                         .out = opt->out,
                         .seed = opt->seed,
                         .robots = opt->robots,
                         .resume = opt->resume};
    LearnSummary s;
    if (opt->gait) {
      // The task's gait entry is replaced by the file given, as an absolute path (a relative
      // --gait is relative to where the command runs, not to the config's folder).
      LearnConfig config = read_learn_config(request.config);
      if (!config.task.has("gait")) {
        throw InputError(config.file.string(), "task.gait", "a task with a gait setting for --gait",
                         "a '" + config.task.get_string("name", "?") + "' task without one");
      }
      YAML::Node task = config.task.yaml();
      task["gait"] = std::filesystem::absolute(*opt->gait).lexically_normal().string();
      if (request.seed) config.seed = *request.seed;
      if (request.robots) config.robots = *request.robots;
      s = run_learning(config, request.out, request.resume, std::cerr);
    } else {
      s = run_learning(request, std::cerr);
    }
    std::cout << "learned in " << s.iterations << " iterations, " << s.trials << " trials, "
              << fmt_num(s.robot_seconds) << " s of robot time: score " << std::setprecision(4)
              << s.score << " (" << s.score_unit << ") -> " << s.result_file.string() << std::endl;
  });
}

}  // namespace laylearn::cli
