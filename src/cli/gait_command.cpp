// laylearn gait walk | traverse [--trace FILE [--trace-bodies camera|servo]] [--backend ...]: judging a gait file
// on its own.
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <optional>
#include <stdexcept>
#include <memory>
#include <nlohmann/json.hpp>

#include "cli/backend_options.hpp"
#include "cli/commands.hpp"
#include "cli/shared_options.hpp"
#include "core/errors.hpp"
#include "core/format.hpp"
#include "eval/measurement.hpp"
#include "robot/body_trace.hpp"
#include "robot/gait_file.hpp"
#include "robot/walk_measure.hpp"
#include "tasks/gait_traversal.hpp"
#include "tasks/task_registry.hpp"
#include "tasks/traversal_summary.hpp"

namespace laylearn::cli {

namespace {

struct WalkOptions {
  std::string gait;
  double seconds = 10, forward = 1, turn = 0;
  std::uint64_t seed = 0;
  bool json = false;
};

void walk(const WalkOptions& o) {
  if (!std::isfinite(o.seconds) || o.seconds <= 0 || o.seconds > 3600)
    throw InputError("<command line>", "--seconds", "a duration in (0, 3600] s", fmt_num(o.seconds));
  const GaitParams gait = read_gait_file(o.gait);
  WalkRequest req;
  req.seconds = o.seconds;
  req.command = {o.forward, o.turn, 0.0};
  req.seed = o.seed;
  const WalkMeasurement m = measure_walk(RobotModel::load(flat_scene_path()), gait, req);
  nlohmann::json out = {{"speed_mm_s", m.speed_mm_s},
                        {"fell", m.fell},
                        {"lateral_drift_mm", m.lateral_drift_mm},
                        {"heading_change_deg", m.heading_change_deg}};
  if (o.json) {
    std::cout << out.dump() << "\n";
    return;
  }
  std::cout << (m.fell ? "fell after " : "walked ") << fmt_num(m.seconds) << " s: " << m.speed_mm_s
            << " mm/s forward, drift " << m.lateral_drift_mm << " mm, turned " << m.heading_change_deg
            << " deg\n";
}

struct TraverseOptions {
  std::optional<std::string> trace, trace_bodies;
  std::string gait;
  int traversals = 3, robots = 1;
  std::uint64_t seed = 0;
  bool json = false;
  BackendOverride backend;
};

void traverse(const TraverseOptions& o) {
  if (o.traversals < 1) throw InputError("<command line>", "--traversals", "at least 1", std::to_string(o.traversals));
  const BodyTraceRate body_rate =
      o.trace_bodies ? parse_body_trace_rate(*o.trace_bodies, "--trace-bodies") : BodyTraceRate::off;
  if (o.trace_bodies && !o.trace)
    throw InputError("", "--trace-bodies", "--trace FILE with it", "--trace-bodies alone");
  const ParameterSpace& space = gait_space();
  const GaitParams gait = read_gait_file(o.gait);
  const BackendConfig backend = apply_backend_override(BackendConfig{}, o.backend);
  if (o.trace && backend.kind != BackendKind::threads) {
    throw InputError("", "--trace", "the threads backend (traces are recorded in this process)",
                     "the " + backend_name(backend.kind) + " backend");
  }
  const ConfigNode node = ConfigNode::parse("{name: gait_traversal}", "<gait traverse>");
  const auto task = make_task(node, space, configs_dir());
  auto& traversal = dynamic_cast<GaitTraversalTask&>(*task);
  traversal.set_tracing(o.trace.has_value(), body_rate);
  std::filesystem::path trace_tmp;
  std::ofstream trace_out;
  if (o.trace) {
    trace_tmp = std::filesystem::path(*o.trace).concat(".tmp");
    trace_out.open(trace_tmp, std::ios::binary | std::ios::trunc);
    if (!trace_out)
      throw InputError("", "--trace", "a file that can be written", "'" + *o.trace + "'");
  }
  // Evaluations of 3 traversals, as in learning; evaluation j seeded from Seed(K).child("traverse").child(j).
  const std::vector<EvalJob> jobs =
      fresh_trial_jobs(gait.to_policy(space), o.traversals, 3, Seed(o.seed).child("traverse"));
  MeasuringRobots robots(*task, backend, node, configs_dir(), o.robots, &std::cerr);
  const auto results = robots.measure(jobs, nullptr);
  if (o.trace) {
    // The traversals numbered across the evaluations, as acquisition evaluate's trials.
    int next_trial = 0;
    for (const EvalJob& job : jobs)
      trace_out << traversal.traces().take_numbered(job.seed.value(), next_trial);
    trace_out.close();
    if (!trace_out) throw std::runtime_error("could not write " + trace_tmp.string());
    std::filesystem::rename(trace_tmp, *o.trace);
  }
  TraversalSummary summary;
  double robot_s = 0;
  for (const auto& r : results) {
    for (const auto& t : r.trials) summary.add(t);
    robot_s += r.robot_seconds;
  }
  const long falls = summary.falls;
  const nlohmann::json out = {{"speed_mm_s_mean", summary.mean_speed_mm_s()},
                              {"speeds_mm_s", summary.speeds_mm_s},
                              {"falls", falls},
                              {"robot_seconds", robot_s}};
  if (o.json) {
    std::cout << out.dump() << "\n";
    return;
  }
  std::cout << summary.speeds_mm_s.size() << " traversals: mean "
            << out["speed_mm_s_mean"].get<double>() << " mm/s, " << falls << " falls, " << robot_s
            << " s of robot time\n";
}

}  // namespace

void add_gait_commands(CLI::App& app) {
  auto* gait = app.add_subcommand("gait", "Layer 1: the 12-parameter trot (docs/gait.md)");
  gait->require_subcommand(1);
  auto w = std::make_shared<WalkOptions>();
  auto* walk_cmd = gait->add_subcommand("walk", "Walk a gait on a flat carpet and measure it");
  walk_cmd->add_option("--gait", w->gait, "Gait file (docs/policy-file.md)")->required();
  walk_cmd->add_option("--seconds", w->seconds, "Simulated seconds")->capture_default_str();
  add_seed_option(*walk_cmd, w->seed, "Seed of the small perturbation of the start")
      ->capture_default_str();
  walk_cmd->add_option("--forward", w->forward, "Forward command in [-1, 1]")->check(CLI::Range(-1.0, 1.0))->capture_default_str();
  walk_cmd->add_option("--turn", w->turn, "Turn command in [-1, 1] (+ left)")->check(CLI::Range(-1.0, 1.0))->capture_default_str();
  walk_cmd->add_flag("--json", w->json, "Print JSON");
  walk_cmd->callback([w] { walk(*w); });

  auto t = std::make_shared<TraverseOptions>();
  auto* trav = gait->add_subcommand("traverse", "Time a gait over traversals between landmarks (the gait task's own measurement)");
  trav->add_option("--gait", t->gait, "Gait file (docs/policy-file.md)")->required();
  trav->add_option("--traversals", t->traversals, "Number of timed traversals")->capture_default_str();
  add_seed_option(*trav, t->seed, "Seed of the traversals")->capture_default_str();
  add_robots_option(*trav, t->robots, "Robots walking at once")->capture_default_str();
  trav->add_option("--trace", t->trace, "Write a JSONL trace, one line per camera frame (docs/report.md)");
  trav->add_option("--trace-bodies", t->trace_bodies,
                   "With --trace: every body's pose and the model's geometry, for the 3D replay "
                   "(off, camera: each camera frame, servo: each 8 ms frame)");
  trav->add_flag("--json", t->json, "Print JSON");
  add_backend_options(*trav, t->backend);
  trav->callback([t] {
    // Under mpirun every rank runs this command: rank 0 measures, the others are robots.
    bool served = false;
    const std::unique_ptr<MpiSession> mpi = start_mpi(served);
    if (!served) traverse(*t);
  });
}

}  // namespace laylearn::cli
