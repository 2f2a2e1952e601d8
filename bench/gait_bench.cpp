// Layer 1's costs: wall time of one traversal, and of a batch of policies (an iteration's worth
// of work, scaled down) on 1 and 2 robots, side by side in one run.
//   build/release/bench/gait_bench --benchmark_repetitions=3 --benchmark_report_aggregates_only=true
#include <benchmark/benchmark.h>

#include "core/config_node.hpp"
#include "eval/evaluator.hpp"
#include "robot/gait_file.hpp"
#include "tasks/gait_traversal.hpp"

namespace laylearn {
namespace {

const Task& task() {
  static const auto t =
      make_gait_traversal(ConfigNode::parse("{name: gait_traversal}", "bench"), gait_space(), configs_dir());
  return *t;
}

void BM_OneTraversal(benchmark::State& state) {
  auto worker = task().make_worker();
  const Policy p = gait_space().initial();
  std::uint64_t k = 0;
  double robot_s = 0;
  for (auto _ : state) {
    const auto out = worker->evaluate(p, 1, Seed(++k), nullptr);
    robot_s += out[0].robot_seconds;
  }
  state.counters["robot_s_per_traversal"] = robot_s / static_cast<double>(state.iterations());
  state.counters["real_time_factor"] = benchmark::Counter(robot_s, benchmark::Counter::kIsRate);
}
BENCHMARK(BM_OneTraversal)->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(3);

// Four policies of three traversals each: the shape of an iteration (t = 15 has 15 of these).
void BM_Batch(benchmark::State& state) {
  const int robots = static_cast<int>(state.range(0));
  ThreadEvaluator eval(task(), robots);
  std::vector<EvalJob> jobs;
  for (std::uint64_t j = 0; j < 4; ++j) jobs.push_back({gait_space().initial(), 3, Seed(7).child(j)});
  for (auto _ : state) benchmark::DoNotOptimize(eval.evaluate(jobs, nullptr));
  state.counters["traversals_per_s"] =
      benchmark::Counter(12.0 * static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_Batch)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(1);

}  // namespace
}  // namespace laylearn

BENCHMARK_MAIN();
