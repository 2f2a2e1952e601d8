// Trial throughput of each evaluator backend with 1 and 2 robots on the noisy-quadratic
// benchmark task, and what the robot protocol costs per evaluation (command or mpi vs threads).
// A batch is 16 evaluations of 3 trials. trial_wall_ms = 0 measures pure overhead; 2 ms stands
// in for a robot whose trial takes time, where 2 robots should nearly double throughput.
//   bench: build/release/bench/eval_bench
//   mpi:   mpirun -np 2 (1 robot) or -np 3 (2 robots) build/release/bench/eval_bench
//          --benchmark_filter=Mpi   (rank 0 measures, the other ranks serve)
#include <benchmark/benchmark.h>

#include <cstdlib>
#include <memory>
#include <string>

#include "eval/backend.hpp"
#include "eval/command_evaluator.hpp"
#include "eval/mpi_evaluator.hpp"
#include "eval/mpi_session.hpp"
#include "eval/robot_server.hpp"
#include "tasks/task_registry.hpp"

namespace laylearn {
namespace {

const ParameterSpace kSpace{{{"x", "", 0, 1, -5, 5}, {"y", "", 0, 1, -5, 5}}};

ConfigNode task_node(int wall_ms) {
  return ConfigNode::parse(
      "{name: noisy_quadratic, optimum: {x: 3, y: -2}, noise_sd: 1, "
      "trial_wall_ms: " +
          std::to_string(wall_ms) + "}",
      "bench");
}

std::vector<EvalJob> batch() {
  std::vector<EvalJob> out;
  for (int j = 0; j < 16; ++j) out.push_back({Eigen::Vector2d(j * 0.1, -j * 0.2), 3, Seed(j)});
  return out;
}

void run(benchmark::State& state, Evaluator& evaluator) {
  const auto jobs = batch();
  for (auto _ : state) {
    auto r = evaluator.evaluate(jobs, [](std::size_t, int, const TrialOutcome&) {});
    benchmark::DoNotOptimize(r.data());
  }
  const auto evaluations = static_cast<double>(state.iterations()) * 16;
  state.counters["trials_per_s"] = benchmark::Counter(evaluations * 3, benchmark::Counter::kIsRate);
  state.counters["s_per_evaluation"] =
      benchmark::Counter(evaluations, benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}

// Args: robots, trial_wall_ms.
void BM_Threads(benchmark::State& state) {
  const auto node = task_node(static_cast<int>(state.range(1)));
  const auto task = make_task(node, kSpace, ".");
  ThreadEvaluator e(*task, static_cast<int>(state.range(0)));
  run(state, e);
}

void BM_Command(benchmark::State& state) {
  const auto node = task_node(static_cast<int>(state.range(1)));
  const auto task = make_task(node, kSpace, ".");
  CommandEvaluator e(*task, make_remote_task(node, kSpace, "."), static_cast<int>(state.range(0)),
                     {std::string("'") + LAYLEARN_BINARY + "' robot serve", 60, 60, 1}, nullptr);
  run(state, e);
}

void BM_Mpi(benchmark::State& state) {
  MpiSession* s = MpiSession::current();
  if (!s || s->size() < 2) {
    state.SkipWithError("run under mpirun -np 2 or 3");
    return;
  }
  const auto node = task_node(static_cast<int>(state.range(1)));
  const auto task = make_task(node, kSpace, ".");
  MpiEvaluator e(*task, make_remote_task(node, kSpace, "."), *s);
  state.counters["robots"] = s->size() - 1;
  run(state, e);
}

#define LAYLEARN_EVAL_BENCH(fn, ...) \
  BENCHMARK(fn)->Args(__VA_ARGS__)->Repetitions(5)->ReportAggregatesOnly(true)->UseRealTime()
LAYLEARN_EVAL_BENCH(BM_Threads, {1, 0});
LAYLEARN_EVAL_BENCH(BM_Threads, {2, 0});
LAYLEARN_EVAL_BENCH(BM_Threads, {1, 2});
LAYLEARN_EVAL_BENCH(BM_Threads, {2, 2});
LAYLEARN_EVAL_BENCH(BM_Command, {1, 0});
LAYLEARN_EVAL_BENCH(BM_Command, {2, 0});
LAYLEARN_EVAL_BENCH(BM_Command, {1, 2});
LAYLEARN_EVAL_BENCH(BM_Command, {2, 2});
LAYLEARN_EVAL_BENCH(BM_Mpi, {0, 0});
LAYLEARN_EVAL_BENCH(BM_Mpi, {0, 2});

}  // namespace
}  // namespace laylearn

int main(int argc, char** argv) {
  using laylearn::MpiSession;
  std::unique_ptr<MpiSession> mpi;
  if (MpiSession::launched_by_mpirun()) {
    mpi = std::make_unique<MpiSession>();
    if (mpi->rank() > 0) {
      laylearn::RobotServer server(&laylearn::make_task, laylearn::task_names(), "bench-rank");
      mpi->serve(server);
      return 0;
    }
  }
  benchmark::Initialize(&argc, argv);
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
