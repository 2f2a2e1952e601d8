// The learner's own cost per iteration, to set beside a trial's (seconds on a robot):
// one ask() and one tell() of the policy gradient with Kohl & Stone's gait setting, t = 15
// policies of 12 parameters.
#include <benchmark/benchmark.h>

#include "learn/policy_gradient.hpp"

namespace laylearn {
namespace {

void BM_PolicyGradientAskTell_t15_12dims(benchmark::State& state) {
  std::vector<Dimension> dims;
  for (int i = 0; i < 12; ++i) dims.push_back({"p" + std::to_string(i), "cm", 5, 0.35, -20, 20});
  const ParameterSpace space(dims);
  PolicyGradientSettings s;
  s.policies_per_iteration = 15;
  s.include_base = false;
  PolicyGradient pg(space, s, Seed(1));
  std::vector<Evaluated> told;
  for (auto _ : state) {
    auto batch = pg.ask();
    told.clear();
    // A score that depends on the policy, so the update has something to follow.
    for (auto& c : batch) {
      const double score = -c.values.squaredNorm();
      told.push_back({std::move(c), score});
    }
    pg.tell(told);
    benchmark::DoNotOptimize(pg.recommend().data());
  }
}
BENCHMARK(BM_PolicyGradientAskTell_t15_12dims)
    ->Repetitions(10)
    ->ReportAggregatesOnly(true)
    ->Unit(benchmark::kMicrosecond);

}  // namespace
}  // namespace laylearn

BENCHMARK_MAIN();
