#include <gtest/gtest.h>

#include "benchmarks.hpp"
#include "learn/random_search.hpp"

namespace laylearn {
namespace {

const ParameterSpace kSpace({{"a", "", 0, 1, -2, 6}, {"b", "", 0.5, 0.1, 0, 1}});

TEST(RandomSearch, SamplesUniformlyWithinTheBoundsAfterTheInitialPolicy) {
  auto l = testing::make(make_random_search, "{name: random_search, policies_per_iteration: 20000}",
                         kSpace, Seed(5));
  const auto asked = l->ask();
  EXPECT_EQ(asked[0].values, kSpace.initial());
  double sa = 0, sb = 0, below_quarter = 0;
  for (std::size_t k = 1; k < asked.size(); ++k) {
    sa += asked[k].values[0];
    sb += asked[k].values[1];
    below_quarter += asked[k].values[0] < 0 ? 1 : 0;
  }
  const double n = static_cast<double>(asked.size() - 1);
  // Means 2 and 0.5 (sd of the mean: 8/sqrt(12 n) = 0.016, 0.002); a quarter of a below 0.
  EXPECT_NEAR(sa / n, 2.0, 0.07);
  EXPECT_NEAR(sb / n, 0.5, 0.009);
  EXPECT_NEAR(below_quarter / n, 0.25, 0.013);
}

std::vector<Evaluated> scored(const std::vector<Candidate>& asked, std::vector<double> scores) {
  std::vector<Evaluated> out;
  for (std::size_t k = 0; k < asked.size(); ++k) out.push_back({asked[k], scores[k]});
  return out;
}

TEST(RandomSearch, RecommendsTheBestScoreOrWithReEvaluationTheBestMean) {
  auto plain = testing::make(make_random_search, "{name: random_search, policies_per_iteration: 3}",
                             kSpace, Seed(5));
  auto asked = plain->ask();
  plain->tell(scored(asked, {0.1, 0.8, 0.3}));
  EXPECT_EQ(plain->recommend(), asked[1].values);

  auto re = testing::make(make_random_search,
                          "{name: random_search, policies_per_iteration: 3, reevaluate_best: true}",
                          kSpace, Seed(5));
  asked = re->ask();
  re->tell(scored(asked, {0.1, 0.8, 0.3}));
  const Policy lucky = asked[1].values;
  asked = re->ask();
  EXPECT_EQ(asked[0].values, lucky);
  // Its mean falls to (0.8 + 0.2) / 2 = 0.5; a new point scoring 0.6 takes over, one of 0.45 not.
  re->tell(scored(asked, {0.2, 0.45, 0.6}));
  EXPECT_EQ(re->recommend(), asked[2].values);
}

}  // namespace
}  // namespace laylearn
