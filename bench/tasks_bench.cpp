// Wall time of ball-acquisition trials: one trial on one robot, and 12-trial
// evaluations on ThreadEvaluator with 1 and 2 robots (a batch of 2 evaluations per iteration, so
// two robots have one each; "per_evaluation" is the wall time divided by the evaluations).
// And what the project adds to the physics (docs/performance.md): a real acquisition trial and
// a real traversal on the learned gait, each run through its task (BM_*ThroughTask) and its
// recorded frames replayed through bare mj_step from the same states (BM_*BareSteps, which
// checks that every frame's replay ends in the next recorded state, bit for bit), and the same
// states stepped with the dense Jacobian the scene used before its sparse one
// (BM_*BareStepsDenseJacobian: what the sparse layout saves a step). And one
// learning iteration of each layer of configs/paper.yaml (the policy gradient's first batch) on 1
// and 2 robots (BM_*Iteration, one run each: they take minutes). Run:
//   build/release/bench/tasks_bench --benchmark_repetitions=5
//   --benchmark_report_aggregates_only=true
#include <benchmark/benchmark.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <functional>
#include <memory>
#include <numeric>
#include <span>
#include <vector>

#include "core/config_node.hpp"
#include "core/policy_file.hpp"
#include "eval/evaluator.hpp"
#include "learn/policy_gradient.hpp"
#include "robot/contact_filter.hpp"
#include "robot/frame_recording.hpp"
#include "robot/gait_file.hpp"
#include "robot/model.hpp"
#include "tasks/ball_acquisition.hpp"
#include "tasks/gait_traversal.hpp"
#include "tasks/task_registry.hpp"

namespace laylearn {
namespace {

const Task& acquisition() {
  static const auto t =
      make_task(ConfigNode::parse("{name: ball_acquisition, gait: gait-initial.yaml}", "bench"),
                acquisition_space(), configs_dir());
  return *t;
}

void BM_AcquisitionTrial(benchmark::State& state) {
  auto worker = acquisition().make_worker();
  const Policy p = acquisition_space().initial();
  std::uint64_t k = 0;
  double robot_s = 0;
  for (auto _ : state) {
    const auto out = worker->evaluate(p, 1, Seed(1000 + k++), nullptr);
    robot_s += out[0].robot_seconds;
  }
  state.counters["robot_s_per_trial"] = robot_s / static_cast<double>(k);
  state.counters["trials"] =
      benchmark::Counter(static_cast<double>(k), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_AcquisitionTrial)->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_AcquisitionEvaluations(benchmark::State& state) {
  ThreadEvaluator evaluator(acquisition(), static_cast<int>(state.range(0)));
  const Policy p = acquisition_space().initial();
  std::uint64_t k = 0;
  for (auto _ : state) {
    std::vector<EvalJob> jobs;
    for (int j = 0; j < 2; ++j) jobs.push_back({p, 12, Seed(5000 + k++)});
    benchmark::DoNotOptimize(evaluator.evaluate(jobs, nullptr));
  }
  state.counters["per_evaluation"] = benchmark::Counter(
      static_cast<double>(k), benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}
BENCHMARK(BM_AcquisitionEvaluations)
    ->Arg(1)
    ->Arg(2)
    ->ArgName("robots")
    ->Unit(benchmark::kSecond)
    ->UseRealTime()
    ->Iterations(2);

// --- The project's overhead over bare mj_step, on the states of real trials ---------------------

const Task& acquisition_on_learned_gait() {
  static const auto t =
      make_task(ConfigNode::parse("{name: ball_acquisition, gait: gait-learned.yaml}", "bench"),
                acquisition_space(), configs_dir());
  return *t;
}

const Task& traversal() {
  static const auto t = make_gait_traversal(ConfigNode::parse("{name: gait_traversal}", "bench"),
                                            gait_space(), configs_dir());
  return *t;
}

const Policy& learned_gait() {
  static const Policy p = read_policy_file(configs_dir() + "/gait-learned.yaml", gait_space());
  return p;
}

struct Recorded {
  std::vector<RecordedFrame> frames;
  int substeps = 0;     // physics steps a frame
  double timestep = 0;  // s, a physics step
};

// One evaluation of `trials` trials, every control frame's state recorded, with the physics
// steps a frame takes and their length on the scene the replay steps (the tasks here run on it).
Recorded record(const Task& task, const Policy& p, int trials, Seed seed) {
  auto worker = task.make_worker();
  FrameRecording recording;
  worker->evaluate(p, trials, seed, nullptr);
  const auto scene = RobotModel::load(default_scene_path());
  return {recording.frames(), scene->frame_substeps(), scene->model()->opt.timestep};
}

const Recorded& acquisition_recording() {
  static const Recorded r =
      record(acquisition_on_learned_gait(), acquisition_space().initial(), 3, Seed(20261218));
  return r;
}
const Recorded& traversal_recording() {
  static const Recorded r = record(traversal(), learned_gait(), 2, Seed(20261218));
  return r;
}

void steps_counters(benchmark::State& state, const Recorded& r) {
  const double steps = static_cast<double>(r.frames.size()) * r.substeps;
  state.SetItemsProcessed(static_cast<int64_t>(steps * static_cast<double>(state.iterations())));
  state.counters["physics_steps"] = steps;
  state.counters["real_time_factor"] = benchmark::Counter(
      steps * r.timestep * static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}

// Where a bare step's time goes, from one untimed pass over the recorded frames: MuJoCo's own
// timers (mjcb_time) as shares of mj_step, and per step the contacts, constraint rows, solver
// iterations, the geom pairs that reach the contact filter and the ones it passes on to the
// narrowphase.
std::atomic<long> g_pairs{0}, g_passed{0};
int counting_filter(const mjModel* m, mjData* d, int g1, int g2) {
  ++g_pairs;
  const int reject = exact_contact_filter(m, d, g1, g2);
  if (!reject) ++g_passed;
  return reject;
}
mjtNum wall_us() {
  return static_cast<mjtNum>(std::chrono::duration_cast<std::chrono::nanoseconds>(
                                 std::chrono::steady_clock::now().time_since_epoch())
                                 .count()) /
         1000.0;
}
void step_breakdown(benchmark::State& state, const mjModel* m, mjData* d, const Recorded& r) {
  g_pairs = g_passed = 0;
  mjcb_contactfilter = counting_filter;
  mjcb_time = wall_us;
  for (auto& t : d->timer) t = {0, 0};
  double contacts = 0, rows = 0, iterations = 0, steps = 0;
  int most_contacts = 0, most_rows = 0;  // against the scene's <size nconmax njmax>
  for (const RecordedFrame& f : r.frames) {
    restore_frame(m, d, f);
    for (int k = 0; k < r.substeps; ++k) {
      mj_step(m, d);
      contacts += d->ncon;
      rows += d->nefc;
      most_contacts = std::max(most_contacts, d->ncon);
      most_rows = std::max(most_rows, d->nefc);
      iterations += d->solver_iter;
      steps += 1;
    }
  }
  mjcb_time = nullptr;
  mjcb_contactfilter = exact_contact_filter;  // what RobotModel installed
  const double step_us = d->timer[mjTIMER_STEP].duration;
  const auto share = [&](int t) { return d->timer[t].duration / step_us; };
  state.counters["share_collision"] = share(mjTIMER_POS_COLLISION);
  state.counters["share_constraint_solve"] = share(mjTIMER_CONSTRAINT);
  state.counters["share_make_constraints"] = share(mjTIMER_POS_MAKE);
  state.counters["share_kinematics"] = share(mjTIMER_POS_KINEMATICS);
  state.counters["share_inertia"] = share(mjTIMER_POS_INERTIA);
  state.counters["share_velocity"] = share(mjTIMER_VELOCITY);
  state.counters["contacts_per_step"] = contacts / steps;
  state.counters["constraint_rows_per_step"] = rows / steps;
  state.counters["most_contacts_in_a_step"] = most_contacts;
  state.counters["most_constraint_rows_in_a_step"] = most_rows;
  state.counters["solver_iterations_per_step"] = iterations / steps;
  state.counters["pairs_filtered_per_step"] = static_cast<double>(g_pairs) / steps;
  state.counters["narrowphase_per_step"] = static_cast<double>(g_passed) / steps;
}

// `jacobian`: the scene's own option (-1) or another (mjJAC_DENSE: the layout models/scene.xml
// used before it chose the sparse one; docs/performance.md, "The sparse Jacobian"). With another
// layout the replay steps the same states in another rounding, so frames_not_reproduced counts
// the frames whose bits differ.
void replay(benchmark::State& state, const Recorded& r, int jacobian = -1) {
  auto model = RobotModel::load(default_scene_path());
  std::unique_ptr<mjModel, decltype(&mj_deleteModel)> own(nullptr, &mj_deleteModel);
  if (jacobian >= 0) {
    own.reset(mj_copyModel(nullptr, model->model()));
    own->opt.jacobian = jacobian;
  }
  const mjModel* m = own != nullptr ? own.get() : model->model();
  std::unique_ptr<mjData, decltype(&mj_deleteData)> data(mj_makeData(m), &mj_deleteData);
  mjData* d = data.get();
  // Every frame replayed from its recorded state must end in the next recorded state (frames
  // where the task reset the robot, a new placement or a fall, excepted: they are few).
  long mismatches = 0;
  for (std::size_t i = 0; i + 1 < r.frames.size(); ++i) {
    restore_frame(m, d, r.frames[i]);
    for (int k = 0; k < r.substeps; ++k) mj_step(m, d);
    mismatches += !same_state(m, d, r.frames[i + 1]);
  }
  for (auto _ : state) {
    for (const RecordedFrame& f : r.frames) {
      restore_frame(m, d, f);
      for (int k = 0; k < r.substeps; ++k) mj_step(m, d);
    }
  }
  state.counters["frames_not_reproduced"] = static_cast<double>(mismatches);
  steps_counters(state, r);
  step_breakdown(state, m, d, r);
}

void BM_AcquisitionTrialsBareSteps(benchmark::State& state) {
  replay(state, acquisition_recording());
}
BENCHMARK(BM_AcquisitionTrialsBareSteps)->Unit(benchmark::kMillisecond)->UseRealTime();

// The same states stepped with the dense Jacobian: what the scene's sparse one saves a step.
void BM_AcquisitionTrialsBareStepsDenseJacobian(benchmark::State& state) {
  replay(state, acquisition_recording(), mjJAC_DENSE);
}
BENCHMARK(BM_AcquisitionTrialsBareStepsDenseJacobian)->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_AcquisitionTrialsThroughTask(benchmark::State& state) {
  const Recorded& r = acquisition_recording();
  auto worker = acquisition_on_learned_gait().make_worker();
  for (auto _ : state) {
    benchmark::DoNotOptimize(
        worker->evaluate(acquisition_space().initial(), 3, Seed(20261218), nullptr));
  }
  steps_counters(state, r);
}
BENCHMARK(BM_AcquisitionTrialsThroughTask)->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_TraversalsBareSteps(benchmark::State& state) { replay(state, traversal_recording()); }
BENCHMARK(BM_TraversalsBareSteps)->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_TraversalsBareStepsDenseJacobian(benchmark::State& state) {
  replay(state, traversal_recording(), mjJAC_DENSE);
}
BENCHMARK(BM_TraversalsBareStepsDenseJacobian)->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_TraversalsThroughTask(benchmark::State& state) {
  const Recorded& r = traversal_recording();
  auto worker = traversal().make_worker();
  for (auto _ : state) {
    benchmark::DoNotOptimize(worker->evaluate(learned_gait(), 2, Seed(20261218), nullptr));
  }
  steps_counters(state, r);
}
BENCHMARK(BM_TraversalsThroughTask)->Unit(benchmark::kMillisecond)->UseRealTime();

// What a worker costs to make (its mjData, whose buffers the scene's <size> sizes, allocated and
// cleared; the robot, ball and behaviour built; the scene itself is loaded once, by the task):
// once per robot and evaluation batch in RobotPool, once per robot in ThreadEvaluator.
void BM_MakeWorker(benchmark::State& state, const Task& (*task)()) {
  for (auto _ : state) benchmark::DoNotOptimize(task().make_worker());
}
BENCHMARK_CAPTURE(BM_MakeWorker, acquisition, &acquisition_on_learned_gait)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();
BENCHMARK_CAPTURE(BM_MakeWorker, traversal, &traversal)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

// --- One learning iteration of each layer of configs/paper.yaml, on 1 and 2 robots ------------

// The batch the policy gradient asks for first from `space`'s initial policy: t policies (the
// base among them when `include_base`).
std::vector<EvalJob> first_batch(const ParameterSpace& space, int t, bool include_base,
                                 int trials) {
  PolicyGradientSettings s;
  s.policies_per_iteration = t;
  s.include_base = include_base;
  PolicyGradient pg(space, s, Seed(7));
  std::vector<EvalJob> jobs;
  std::uint64_t k = 0;
  for (auto& c : pg.ask()) jobs.push_back({c.values, trials, Seed(900 + k++)});
  return jobs;
}

// The robot time of the longest-running robot when jobs of these lengths go, in the order given,
// each to the robot that is free first (as the evaluator hands them out).
double makespan(const std::vector<double>& lengths, int robots) {
  std::vector<double> busy(static_cast<std::size_t>(robots), 0.0);
  for (const double l : lengths) *std::min_element(busy.begin(), busy.end()) += l;
  return *std::max_element(busy.begin(), busy.end());
}

// Counters: robot_s, the real-time factor, and the speed-up over one robot that the batch's job
// lengths allow at best (robot time over the makespan, every robot stepping at the same rate):
// `order_bound` with the jobs handed out in order, `longest_first_bound` longest first; with one
// robot, `two_robot_wall_bound`: the same in-order bound for two robots on the jobs' wall times.
void iteration(benchmark::State& state, const Task& task, const std::vector<EvalJob>& jobs) {
  const int robots = static_cast<int>(state.range(0));
  ThreadEvaluator evaluator(task, robots);
  double robot_s = 0;
  std::vector<double> lengths, walls;
  for (auto _ : state) {
    std::vector<EvalResult> results;
    walls.clear();
    if (robots == 1) {  // one job at a time, so each job's wall time is known too
      for (const EvalJob& job : jobs) {
        const auto start = std::chrono::steady_clock::now();
        results.push_back(evaluator.evaluate(std::span(&job, 1), nullptr).at(0));
        walls.push_back(
            std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
      }
    } else {
      results = evaluator.evaluate(jobs, nullptr);
    }
    lengths.clear();
    for (const auto& r : results) {
      robot_s += r.robot_seconds;
      lengths.push_back(r.robot_seconds);
    }
  }
  // With one robot: the speed-up two robots could reach at best on these jobs' wall times, in
  // order.
  if (!walls.empty())
    state.counters["two_robot_wall_bound"] =
        std::accumulate(walls.begin(), walls.end(), 0.0) / makespan(walls, 2);
  state.counters["robot_s"] = robot_s / static_cast<double>(state.iterations());
  state.counters["real_time_factor"] = benchmark::Counter(robot_s, benchmark::Counter::kIsRate);
  const double total = std::accumulate(lengths.begin(), lengths.end(), 0.0);
  state.counters["order_bound"] = total / makespan(lengths, robots);
  std::vector<double> sorted = lengths;
  std::sort(sorted.begin(), sorted.end(), std::greater<>());
  state.counters["longest_first_bound"] = total / makespan(sorted, robots);
  state.counters["longest_job_s"] = sorted.empty() ? 0.0 : sorted.front();
}

// Gait layer: t = 15 perturbations of 3 traversals each (Kohl & Stone).
void BM_GaitIteration(benchmark::State& state) {
  static const auto jobs = first_batch(gait_space(), 15, false, 3);
  iteration(state, traversal(), jobs);
}
BENCHMARK(BM_GaitIteration)
    ->Arg(1)
    ->Arg(2)
    ->ArgName("robots")
    ->Unit(benchmark::kSecond)
    ->UseRealTime()
    ->Iterations(1);

// Acquisition layer: the base and 7 perturbations of 12 trials each (Table II, Fig. 4), continuous
// trials on the learned gait as in configs/paper.yaml.
const Task& paper_acquisition() {
  static const auto t =
      make_task(ConfigNode::parse(
                    "{name: ball_acquisition, gait: gait-learned.yaml, mode: continuous}", "bench"),
                acquisition_space(), configs_dir());
  return *t;
}
void BM_AcquisitionIteration(benchmark::State& state) {
  static const auto jobs = first_batch(acquisition_space(), 8, true, 12);
  iteration(state, paper_acquisition(), jobs);
}
BENCHMARK(BM_AcquisitionIteration)
    ->Arg(1)
    ->Arg(2)
    ->ArgName("robots")
    ->Unit(benchmark::kSecond)
    ->UseRealTime()
    ->Iterations(1);

}  // namespace
}  // namespace laylearn
BENCHMARK_MAIN();
