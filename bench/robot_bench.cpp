// Simulation speed of one ERS-7 on one core: bare mj_step on the model versus Robot::step_frame
// (servo layer included), standing and trotting. items_per_second = physics steps per second;
// realtime = simulated seconds per wall-clock second. Run:
//   build/release/bench/robot_bench --benchmark_repetitions=5
//   --benchmark_report_aggregates_only=true
#include <benchmark/benchmark.h>

#include <cmath>
#include <numbers>

#include "robot/robot.hpp"

namespace laylearn {
namespace {

std::shared_ptr<const RobotModel> scene() {
  static const auto m = RobotModel::load(flat_scene_path());
  return m;
}

void count(benchmark::State& state, double steps, double dt) {
  state.SetItemsProcessed(static_cast<int64_t>(steps));
  state.counters["realtime"] = benchmark::Counter(steps * dt, benchmark::Counter::kIsRate);
}

// The same standing robot state, stepped by bare mj_step with the actuator controls held.
void BM_BareMjStep(benchmark::State& state) {
  Robot robot(scene());
  robot.reset(0, 0, 0, default_stance());
  const mjModel* m = robot.model();
  mjData* d = mj_copyData(nullptr, m, robot.data());
  double steps = 0;
  for (auto _ : state) {
    mj_step(m, d);
    ++steps;
  }
  count(state, steps, m->opt.timestep);
  mj_deleteData(d);
}
BENCHMARK(BM_BareMjStep);

void BM_RobotStandingFrame(benchmark::State& state) {
  Robot robot(scene());
  robot.reset(0, 0, 0, default_stance());
  double steps = 0;
  for (auto _ : state) {
    robot.step_frame();
    steps += robot.robot_model().frame_substeps();
  }
  count(state, steps, robot.model()->opt.timestep);
}
BENCHMARK(BM_RobotStandingFrame);

// Trotting in place through the IK every frame (0.5 s cycle): the servo layer and IK at work.
void BM_RobotTrottingFrame(benchmark::State& state) {
  Robot robot(scene());
  const auto targets = [](double t) {
    JointAngles a = default_stance();
    for (Leg leg : kLegs) {
      const bool pair_a = leg == Leg::LF || leg == Leg::RH;
      const double phase = std::fmod(t / 0.5 + (pair_a ? 0.0 : 0.5), 1.0);
      const LegGeometry& g = leg_geometry(leg);
      Vec3mm p{g.j1.x, g.side_sign * 72.0, -110.0};
      if (phase >= 0.5) p.z += 20 * std::sin(std::numbers::pi * (phase - 0.5) / 0.5);
      const IkResult r = leg_ik(leg, p);
      if (r.ok()) {
        a[leg_joint(leg, 0)] = r.angles.rotator_deg;
        a[leg_joint(leg, 1)] = r.angles.elevator_deg;
        a[leg_joint(leg, 2)] = r.angles.knee_deg;
      }
    }
    return a;
  };
  robot.reset(0, 0, 0, targets(0));
  double steps = 0;
  for (auto _ : state) {
    robot.set_targets_deg(targets(robot.time_s() + RobotModel::kFrameSeconds));
    robot.step_frame();
    steps += robot.robot_model().frame_substeps();
  }
  count(state, steps, robot.model()->opt.timestep);
  if (robot.fallen()) state.SkipWithError("the trotting robot fell");
}
BENCHMARK(BM_RobotTrottingFrame);

// The IK alone, per leg solve (the trot above makes four per frame).
void BM_LegIk(benchmark::State& state) {
  double z = -100;
  for (auto _ : state) {
    z = z < -120 ? -100 : z - 0.01;
    benchmark::DoNotOptimize(leg_ik(Leg::LF, {70, 67.2, z}));
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_LegIk);

}  // namespace
}  // namespace laylearn

BENCHMARK_MAIN();
