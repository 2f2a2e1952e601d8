#include <gtest/gtest.h>

#include <cmath>

#include "benchmarks.hpp"
#include "learn/genetic.hpp"

namespace laylearn {
namespace {

TEST(Genetic, KeepsTheEliteUnchangedAndEvaluatesItAgain) {
  const ParameterSpace space = testing::uniform_space(3, 0, 1, -10, 10);
  auto l = testing::make(make_genetic, "{name: genetic, policies_per_iteration: 6, elitism: 2}",
                         space, Seed(3));
  const auto first = l->ask();
  ASSERT_EQ(first.size(), 6u);
  EXPECT_EQ(first[0].values, space.initial());
  std::vector<Evaluated> told;
  const double scores[] = {0.1, 0.7, 0.3, 0.9, 0.2, 0.0};
  for (std::size_t k = 0; k < first.size(); ++k) told.push_back({first[k], scores[k]});
  l->tell(told);
  EXPECT_EQ(l->recommend(), first[3].values);
  const auto next = l->ask();
  EXPECT_EQ(next[0].values, first[3].values);
  EXPECT_EQ(next[1].values, first[1].values);
  EXPECT_EQ(next[0].annotations["role"], "elite");
  EXPECT_EQ(next[2].annotations["role"], "offspring");
}

TEST(Genetic, MutationSdIsTheIncrementTimesTheScale) {
  // One generation from identical parents, no crossover, every gene mutated: the offspring's
  // deviations are N(0, (0.5 * increment)^2), increment 2 for a and 0.1 for b.
  const ParameterSpace space({{"a", "", 0, 2, -100, 100}, {"b", "", 0, 0.1, -100, 100}});
  auto l =
      testing::make(make_genetic,
                    "{name: genetic, policies_per_iteration: 4000, initial_spread: 0, elitism: 0, "
                    "crossover_rate: 0, mutation_rate: 1, mutation_scale: 0.5}",
                    space, Seed(8));
  const auto first = l->ask();
  std::vector<Evaluated> told;
  for (const auto& c : first) told.push_back({c, 0.0});
  l->tell(told);
  double sa = 0, sb = 0;
  const auto next = l->ask();
  for (const auto& c : next) {
    sa += c.values[0] * c.values[0];
    sb += c.values[1] * c.values[1];
  }
  const double n = static_cast<double>(next.size());
  // The sd of a sample sd of 4000 normals is about 1.1 %; allow 4 %.
  EXPECT_NEAR(std::sqrt(sa / n), 1.0, 0.04);
  EXPECT_NEAR(std::sqrt(sb / n), 0.05, 0.002);
}

}  // namespace
}  // namespace laylearn
