#include <gtest/gtest.h>

#include "benchmarks.hpp"
#include "learn/cmaes.hpp"

namespace laylearn {
namespace {

TEST(Cmaes, DefaultPopulationIsFourPlusThreeLogN) {
  // lambda = 4 + floor(3 ln n): 8 for n = 5 (3 ln 5 = 4.83), 11 for n = 12 (3 ln 12 = 7.45).
  for (auto [n, lambda] : {std::pair{5, 8u}, std::pair{12, 11u}, std::pair{1, 4u}}) {
    auto l =
        testing::make(make_cmaes, "{name: cmaes}", testing::uniform_space(n, 0, 1, -5, 5), Seed(1));
    EXPECT_EQ(l->ask().size(), lambda) << "n = " << n;
  }
}

TEST(Cmaes, WorksInIncrementsSoRescalingASpaceRescalesEveryAsk) {
  const ParameterSpace small = testing::uniform_space(3, 1, 1, -4, 6);
  const ParameterSpace big = testing::uniform_space(3, 100, 100, -400, 600);
  auto a = testing::make(make_cmaes, "{name: cmaes}", small, Seed(9));
  auto b = testing::make(make_cmaes, "{name: cmaes}", big, Seed(9));
  for (int g = 0; g < 20; ++g) {
    const auto qa = a->ask(), qb = b->ask();
    std::vector<Evaluated> ta, tb;
    for (std::size_t k = 0; k < qa.size(); ++k) {
      ASSERT_LT((qb[k].values / 100 - qa[k].values).norm(), 1e-9);
      const double score = -(qa[k].values - Policy::Constant(3, 2.5)).squaredNorm();
      ta.push_back({qa[k], score});
      tb.push_back({qb[k], score});
    }
    a->tell(ta);
    b->tell(tb);
  }
}

TEST(Cmaes, ReachesAnOptimumBeyondAnUpperBoundThroughTheMirror) {
  // The unconstrained optimum has a = 7, beyond the bound 5: the best policy in the box has a = 5.
  const ParameterSpace space = testing::uniform_space(3, 0, 1, -5, 5);
  const Policy optimum = (Policy(3) << 7, 1, -2).finished();
  auto l = testing::make(make_cmaes, "{name: cmaes}", space, Seed(2));
  testing::Driver d([&](const Policy& x, Rng&) { return -(x - optimum).squaredNorm(); }, Seed(1));
  d.run_until(*l, space, 1500);
  EXPECT_NEAR(l->recommend()[0], 5.0, 1e-3);
  EXPECT_NEAR(l->recommend()[1], 1.0, 1e-3);
  EXPECT_NEAR(l->recommend()[2], -2.0, 1e-3);
}

}  // namespace
}  // namespace laylearn
