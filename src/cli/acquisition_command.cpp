// laylearn acquisition evaluate [--policy FILE] --gait FILE --trials N [--seed K] [--robots R]
//                               [--mode continuous|reset] [--reward sensor|under_chin]
//                               [--trace FILE [--trace-bodies camera|servo]]
//                               [--trials-out FILE] [--perception FILE] [--capture FILE]
//                               [--json] [--backend threads|command|mpi ...]
#include <nlohmann/json.hpp>

#include <filesystem>
#include <fstream>
#include <iostream>
#include <optional>
#include <string>
#include <vector>

#include "cli/backend_options.hpp"
#include "cli/commands.hpp"
#include "cli/shared_options.hpp"
#include "cli/trials_out.hpp"
#include "core/atomic_file.hpp"
#include "core/config_node.hpp"
#include "core/errors.hpp"
#include "core/excerpt.hpp"
#include "core/format.hpp"
#include "core/policy_file.hpp"
#include "core/stats.hpp"
#include "core/task.hpp"
#include "eval/measurement.hpp"
#include "robot/gait_file.hpp"
#include "robot/perception_config.hpp"
#include "tasks/acquisition_summary.hpp"
#include "tasks/ball_acquisition.hpp"
#include "tasks/task_registry.hpp"

namespace laylearn::cli {
namespace {

constexpr int kTrialsPerEvaluation = 12;  // as in learning (Fig. 4, n = 12)

struct EvaluateOptions {
  std::optional<std::string> policy, trace, trials_out, perception, capture;
  std::optional<std::string> trace_bodies;
  std::string gait, mode = "continuous", reward = "sensor";
  int trials = 0, robots = 1;
  std::uint64_t seed = 1;
  bool json = false;
  BackendOverride backend;
};

void evaluate(const EvaluateOptions& o) {
  // Everything is read and checked before any trial runs.
  const BodyTraceRate body_rate =
      o.trace_bodies ? parse_body_trace_rate(*o.trace_bodies, "--trace-bodies") : BodyTraceRate::off;
  if (o.trace_bodies && !o.trace)
    throw InputError("", "--trace-bodies", "--trace FILE with it", "--trace-bodies alone");
  const std::string policy_path = o.policy ? *o.policy : initial_acquisition_path();
  const ParameterSpace& space = acquisition_space();
  const Policy policy = read_policy_file(policy_path, space);
  if (!std::filesystem::is_regular_file(o.gait)) {
    throw InputError("", "--gait", "an existing gait file",
                     quote_input(o.gait, 300) + ", which does not exist");
  }
  read_gait_file(o.gait);  // checked here, so that an error names the gait file
  const std::string perception_path =
      o.perception ? *o.perception
                   : (std::filesystem::path(configs_dir()) / "perception.yaml").string();
  if (!std::filesystem::is_regular_file(perception_path)) {
    throw InputError("", "--perception", "an existing perception file",
                     quote_input(perception_path, 300) + ", which does not exist");
  }
  load_perception_config(perception_path);
  std::optional<ConfigNode> capture;
  if (o.capture) {
    if (!std::filesystem::is_regular_file(*o.capture)) {
      throw InputError("", "--capture", "an existing file of capture settings",
                       quote_input(*o.capture, 300) + ", which does not exist");
    }
    capture = ConfigNode::load_file(*o.capture);
    read_capture_settings(*capture);  // checked here, so that the error names the file
  }
  check_trials_out(o.trials_out);
  const BackendConfig backend = apply_backend_override(BackendConfig{}, o.backend);
  if (o.trace && backend.kind != BackendKind::threads) {
    throw InputError("", "--trace", "the threads backend (traces are recorded in this process)",
                     "the " + backend_name(backend.kind) + " backend");
  }
  // The task as a config node, so that robot processes build the same task: the files by
  // absolute path, the capture settings inline.
  YAML::Node task_yaml(YAML::NodeType::Map);
  task_yaml["name"] = "ball_acquisition";
  task_yaml["gait"] = std::filesystem::absolute(o.gait).lexically_normal().string();
  task_yaml["mode"] = o.mode;
  task_yaml["reward"] = o.reward;
  task_yaml["perception"] = std::filesystem::absolute(perception_path).lexically_normal().string();
  if (capture) task_yaml["capture"] = YAML::Clone(capture->yaml());
  const ConfigNode task_node(task_yaml, std::make_shared<const std::string>("<acquisition evaluate>"),
                             "task");
  const std::unique_ptr<Task> made = make_task(task_node, space, std::filesystem::current_path());
  auto& task = dynamic_cast<BallAcquisition&>(*made);
  task.set_tracing(o.trace.has_value());
  task.set_body_trace(body_rate);
  std::filesystem::path trace_tmp;
  std::ofstream trace_out;
  if (o.trace) {
    trace_tmp = std::filesystem::path(*o.trace).concat(".tmp");
    trace_out.open(trace_tmp, std::ios::binary | std::ios::trunc);
    if (!trace_out)
      throw InputError("", "--trace", "a file that can be written", quote_input(*o.trace, 300));
  }

  // Evaluations of 12 trials, seeded by their index, so the result is the same for any --robots
  // and any backend.
  const std::vector<EvalJob> jobs = fresh_trial_jobs(policy, o.trials, kTrialsPerEvaluation,
                                                     Seed(o.seed).child("evaluate"));
  MeasuringRobots robots(task, backend, task_node, std::filesystem::current_path(), o.robots,
                         &std::cerr);
  // Progress on stderr, a line as each evaluation of 12 finishes (in the order they finish).
  std::vector<int> finished_trials(jobs.size(), 0);
  std::size_t evaluations_done = 0;
  long trials_done = 0, captures_so_far = 0;
  const JobTrialCallback progress = [&](std::size_t job, int, const TrialOutcome& t) {
    ++trials_done;
    captures_so_far += trial_succeeded(t);
    if (++finished_trials[job] == jobs[job].trials) {
      ++evaluations_done;
      std::cerr << "evaluation " << evaluations_done << "/" << jobs.size() << ": " << trials_done
                << "/" << o.trials << " trials, " << captures_so_far << " captures" << std::endl;
    }
  };
  const std::vector<EvalResult> results = robots.measure(jobs, progress);

  AcquisitionSummary summary;
  for (const EvalResult& r : results)
    for (const TrialOutcome& t : r.trials) summary.add(t);
  if (o.trace) {
    // Trials are numbered across the whole run (evaluation j holds trials 12 j ...), so a trace
    // of several evaluations names each trial once.
    int next_trial = 0;
    for (const EvalJob& job : jobs)
      trace_out << task.traces().take_numbered(job.seed.value(), next_trial);
    trace_out.close();
    if (!trace_out) throw std::runtime_error("could not write " + trace_tmp.string());
    std::filesystem::rename(trace_tmp, *o.trace);
  }
  if (o.trials_out)
    write_file_atomically(*o.trials_out, trial_lines(results, TrialValue::success));
  if (o.json) {
    std::cout << summary.to_json().dump() << std::endl;
  } else {
    const auto [lo, hi] = wilson_interval(summary.successes, summary.trials);
    const long near = summary.near_wall_trials, near_ok = summary.near_wall_successes;
    std::cout << summary.successes << " captures in " << summary.trials
              << " trials: " << fmt_fixed(100 * summary.success_rate(), 1) << "% (95% CI "
              << fmt_fixed(100 * lo, 1) << "-" << fmt_fixed(100 * hi, 1) << "%), "
              << summary.captures_under_chin << " with the ball under the chin; near a wall "
              << near_ok << "/" << near << ", open field " << summary.successes - near_ok << "/"
              << summary.trials - near << "; " << summary.timeouts << " time-outs, "
              << summary.falls << " falls, " << summary.ball_under_robot
              << " with the ball under the robot; "
              << (summary.unstable > 0
                      ? std::to_string(summary.unstable) + " ended by a MuJoCo warning; "
                      : std::string())
              << fmt_fixed(summary.robot_seconds, 1) << " s of robot time" << std::endl;
  }
}

}  // namespace

void add_acquisition_commands(CLI::App& app) {
  auto* family =
      app.add_subcommand("acquisition", "Ball acquisition (layer 2, docs/acquisition.md)");
  family->require_subcommand(1);
  auto* cmd = family->add_subcommand(
      "evaluate", "Run a ball-acquisition policy's trials on a gait and report its success rate");
  auto o = std::make_shared<EvaluateOptions>();
  cmd->add_option("--policy", o->policy,
                  "Acquisition policy file (default: the paper's initial policy, "
                  "configs/acquisition-initial.yaml)");
  cmd->add_option("--gait", o->gait, "The gait file to walk on")->required();
  cmd->add_option("--trials", o->trials, "Number of trials (run as evaluations of 12)")
      ->required()
      ->check(CLI::Range(1, 1000000));
  add_seed_option(*cmd, o->seed, "Seed (evaluation j uses Seed(K).child(\"evaluate\").child(j))");
  add_robots_option(*cmd, o->robots, "Robots evaluating in parallel");
  cmd->add_option("--mode", o->mode,
                  "continuous (trials follow on) or reset (placed anew each trial)")
      ->check(CLI::IsMember({"continuous", "reset"}));
  cmd->add_option("--reward", o->reward,
                  "sensor (a trial scores when the tilt sensor reports a capture, the paper's) or "
                  "under_chin (only a capture with the ball under the chin: docs/acquisition.md)")
      ->check(CLI::IsMember({"sensor", "under_chin"}));
  cmd->add_option("--trace", o->trace, "Write a JSONL trace, one line per camera frame");
  cmd->add_option("--trace-bodies", o->trace_bodies,
                  "With --trace: every body's pose and the model's geometry, for the 3D replay "
                  "(off, camera: each camera frame, servo: each 8 ms frame)");
  cmd->add_option("--perception", o->perception,
                  "The senses' settings (default: configs/perception.yaml)");
  cmd->add_option("--capture", o->capture,
                  "The capture motion's settings, as a task's capture: map (docs/acquisition.md)");
  cmd->add_option("--trials-out", o->trials_out,
                  "Write one JSON line per trial: its outcome and what the robot measured");
  cmd->add_flag("--json", o->json, "Print the result as JSON");
  add_backend_options(*cmd, o->backend);
  cmd->callback([o] {
    // Under mpirun every rank runs this command: rank 0 measures, the others are robots.
    bool served = false;
    const std::unique_ptr<MpiSession> mpi = start_mpi(served);
    if (!served) evaluate(*o);
  });
}

}  // namespace laylearn::cli
