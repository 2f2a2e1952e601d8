#include <gtest/gtest.h>

#include <cmath>
#include <set>

#include "core/rng.hpp"
#include "core/seed.hpp"

namespace laylearn {
namespace {

TEST(Seed, ChildrenArePureFunctionsOfParentAndLabel) {
  const Seed run(42);
  EXPECT_EQ(run.child("gait").child(3).child(7), Seed(42).child("gait").child(3).child(7));
  EXPECT_NE(run.child("gait"), run.child("acquisition"));
  EXPECT_NE(run.child(5), run.child("5"));
  EXPECT_NE(run.child(1).child(2), run.child(2).child(1));
  std::set<std::uint64_t> seen;
  for (int it = 0; it < 20; ++it)
    for (int p = 0; p < 15; ++p)
      for (int t = 0; t < 12; ++t) seen.insert(run.child("layer").child(it).child(p).child(t).value());
  EXPECT_EQ(seen.size(), 20u * 15u * 12u);
}

TEST(Seed, SplitMixMatchesReferenceValues) {
  // First outputs of the reference SplitMix64 generator seeded with 0 are splitmix64(0),
  // splitmix64(0x9e3779b97f4a7c15), ... (Vigna's splitmix64.c).
  EXPECT_EQ(splitmix64(0), 0xe220a8397b1dcdafULL);
  EXPECT_EQ(splitmix64(0x9e3779b97f4a7c15ULL), 0x6e789e6aa1b965f4ULL);
}

TEST(Rng, UniformAndNormalHaveTheRightMoments) {
  Rng rng(Seed(7));
  double sum = 0, sq = 0, nsum = 0, nsq = 0;
  int signs[3] = {0, 0, 0};
  const int n = 200000;
  for (int i = 0; i < n; ++i) {
    double u = rng.uniform01();
    ASSERT_GE(u, 0.0);
    ASSERT_LT(u, 1.0);
    sum += u;
    sq += u * u;
    double z = rng.normal();
    nsum += z;
    nsq += z * z;
    signs[rng.sign() + 1]++;
  }
  EXPECT_NEAR(sum / n, 0.5, 0.005);
  EXPECT_NEAR(sq / n - 0.25, 1.0 / 12, 0.002);
  EXPECT_NEAR(nsum / n, 0.0, 0.01);
  EXPECT_NEAR(nsq / n, 1.0, 0.01);
  for (int c : signs) EXPECT_NEAR(c / double(n), 1.0 / 3, 0.005);
}

TEST(Rng, SavedStateContinuesTheSameStream) {
  Rng a(Seed(3));
  for (int i = 0; i < 11; ++i) a.normal();  // leaves a cached spare normal
  Rng b(Seed(99));
  b.load(a.save());
  EXPECT_EQ(a, b);
  for (int i = 0; i < 100; ++i) ASSERT_EQ(a.normal(), b.normal());
  EXPECT_THROW(b.load("not a state"), std::invalid_argument);
}

}  // namespace
}  // namespace laylearn
