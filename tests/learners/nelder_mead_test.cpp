#include <gtest/gtest.h>

#include "benchmarks.hpp"
#include "learn/nelder_mead.hpp"

namespace laylearn {
namespace {

std::vector<Evaluated> scored(const std::vector<Candidate>& asked, std::vector<double> scores) {
  std::vector<Evaluated> out;
  for (std::size_t k = 0; k < asked.size(); ++k) out.push_back({asked[k], scores[k]});
  return out;
}

Policy p2(double a, double b) { return (Policy(2) << a, b).finished(); }

TEST(NelderMead, FirstSimplexStepsInitialStepIncrementsAlongEachDimension) {
  // b has no room above its start, so its vertex steps down.
  const ParameterSpace space({{"a", "", 1, 0.5, -5, 5}, {"b", "", 9, 1, 0, 10}});
  auto l = testing::make(make_nelder_mead, "{name: nelder_mead}", space, Seed(1));
  const auto asked = l->ask();
  ASSERT_EQ(asked.size(), 3u);
  EXPECT_EQ(asked[0].values, p2(1, 9));
  EXPECT_EQ(asked[1].values, p2(2, 9));
  EXPECT_EQ(asked[2].values, p2(1, 7));
}

TEST(NelderMead, ReflectsExpandsAndReEvaluatesTheBestVertexAsWorkedByHand) {
  const ParameterSpace space({{"a", "", 0, 1, -10, 10}, {"b", "", 0, 1, -10, 10}});
  auto l = testing::make(make_nelder_mead, "{name: nelder_mead}", space, Seed(1));
  auto asked = l->ask();  // (0,0), (2,0), (0,2)
  l->tell(scored(asked, {0, 1, -1}));
  // Worst (0,2); centroid of the others (1,0); reflection (2,-2); the best vertex (2,0) again.
  asked = l->ask();
  ASSERT_EQ(asked.size(), 2u);
  EXPECT_EQ(asked[0].values, p2(2, -2));
  EXPECT_EQ(asked[1].values, p2(2, 0));
  l->tell(scored(asked, {5, 3}));  // (2,0) now averages (1 + 3) / 2 = 2 < 5: expand
  asked = l->ask();
  ASSERT_EQ(asked.size(), 1u);
  EXPECT_EQ(asked[0].values, p2(3, -4));
  l->tell(scored(asked, {6}));  // better than the reflection: the expansion replaces (0,2)
  EXPECT_EQ(l->recommend(), p2(3, -4));
  // Next step: worst (0,0), centroid (2.5,-2), reflection (5,-4).
  asked = l->ask();
  EXPECT_EQ(asked[0].values, p2(5, -4));
  EXPECT_EQ(asked[1].values, p2(3, -4));
}

TEST(NelderMead, ConvergesOnANoiseFreeQuadratic) {
  const ParameterSpace space = testing::uniform_space(3, 0, 1, -10, 10);
  const Policy optimum = (Policy(3) << 1.3, -2.1, 0.7).finished();
  auto l = testing::make(make_nelder_mead, "{name: nelder_mead, reevaluate: 0, restart_below: 0}",
                         space, Seed(1));
  testing::Driver d([&](const Policy& x, Rng&) { return -(x - optimum).squaredNorm(); }, Seed(2));
  d.run_until(*l, space, 300);
  EXPECT_LT((l->recommend() - optimum).norm(), 1e-3);
}

}  // namespace
}  // namespace laylearn
