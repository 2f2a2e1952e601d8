#include <gtest/gtest.h>

#include "benchmarks.hpp"
#include "learn/hill_climb.hpp"

namespace laylearn {
namespace {

const ParameterSpace kSpace({{"a", "mm", 10, 2, 0, 11}, {"b", "deg", 0, 5, -20, 20}});

std::vector<Evaluated> scored(const std::vector<Candidate>& asked, std::vector<double> scores) {
  std::vector<Evaluated> out;
  for (std::size_t k = 0; k < asked.size(); ++k) out.push_back({asked[k], scores[k]});
  return out;
}

TEST(HillClimb, BatchIsTheCurrentPolicyAndNeighboursOneIncrementAway) {
  auto l = testing::make(make_hill_climb, "{name: hill_climb, policies_per_iteration: 30}", kSpace,
                         Seed(4));
  const auto asked = l->ask();
  ASSERT_EQ(asked.size(), 30u);
  EXPECT_EQ(asked[0].values, kSpace.initial());
  for (std::size_t k = 1; k < asked.size(); ++k) {
    const int sa = asked[k].annotations["signs"]["a"], sb = asked[k].annotations["signs"]["b"];
    EXPECT_FALSE(sa == 0 && sb == 0);  // the current policy is not asked twice
    // a = 10 +- 2 is clamped to the upper bound 11.
    EXPECT_EQ(asked[k].values[0], sa > 0 ? 11.0 : 10.0 + 2 * sa);
    EXPECT_EQ(asked[k].values[1], 5.0 * sb);
  }
}

TEST(HillClimb, MovesToTheBestNeighbourOnlyIfItBeatsTheCurrentPolicysFreshScore) {
  auto l = testing::make(make_hill_climb, "{name: hill_climb, policies_per_iteration: 4}", kSpace,
                         Seed(4));
  auto asked = l->ask();
  l->tell(scored(asked, {0.5, 0.2, 0.9, 0.4}));
  EXPECT_EQ(l->recommend(), asked[2].values);
  // The new current policy scored 0.9 once; re-evaluated it scores 0.3 and a neighbour 0.35:
  // the climber moves on instead of holding on to its lucky 0.9.
  asked = l->ask();
  EXPECT_EQ(asked[0].values, l->recommend());
  l->tell(scored(asked, {0.3, 0.35, 0.1, 0.2}));
  EXPECT_EQ(l->recommend(), asked[1].values);
  // No neighbour beats the current policy: it stays.
  asked = l->ask();
  l->tell(scored(asked, {0.6, 0.6, 0.5, 0.1}));
  EXPECT_EQ(l->recommend(), asked[0].values);
}

}  // namespace
}  // namespace laylearn
