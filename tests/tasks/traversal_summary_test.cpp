// TraversalSummary: the speeds in trial order, the falls counted from each trial's detail.
#include "tasks/traversal_summary.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

namespace laylearn {
namespace {

TrialOutcome traversal(double speed, bool fell) {
  TrialOutcome t;
  t.value = speed;
  t.robot_seconds = 5;
  t.detail = {{"fell", fell}};
  return t;
}

TEST(TraversalSummary, KeepsTheSpeedsInOrderAndCountsTheFalls) {
  const std::vector<TrialOutcome> trials = {traversal(300, false), traversal(250, true),
                                            traversal(0, true), traversal(310, false)};
  const TraversalSummary s = TraversalSummary::of(trials);
  EXPECT_EQ(s.speeds_mm_s, (std::vector<double>{300, 250, 0, 310}));
  EXPECT_EQ(s.falls, 2);
  EXPECT_DOUBLE_EQ(s.mean_speed_mm_s(), 215.0);
}

TEST(TraversalSummary, ATrialWithoutAFellEntryIsNoFallAndNoTraversalsHaveNoMean) {
  TrialOutcome t;
  t.value = 200;
  TraversalSummary s;
  s.add(t);
  EXPECT_EQ(s.falls, 0);
  EXPECT_DOUBLE_EQ(s.mean_speed_mm_s(), 200.0);
  EXPECT_TRUE(std::isnan(TraversalSummary{}.mean_speed_mm_s()));
}

}  // namespace
}  // namespace laylearn
