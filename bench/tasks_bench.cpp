// Wall time of ball-acquisition trials (issue 5): one trial on one robot, and 12-trial
// evaluations on ThreadEvaluator with 1 and 2 robots (a batch of 2 evaluations per iteration, so
// two robots have one each; "per_evaluation" is the wall time divided by the evaluations). Run:
//   build/release/bench/tasks_bench --benchmark_repetitions=3
//   --benchmark_report_aggregates_only=true
#include <benchmark/benchmark.h>

#include <vector>

#include "core/config_node.hpp"
#include "eval/evaluator.hpp"
#include "robot/gait_file.hpp"
#include "tasks/ball_acquisition.hpp"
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

}  // namespace
}  // namespace laylearn
BENCHMARK_MAIN();
