#include "robot/percept_delay.hpp"

#include <gtest/gtest.h>

#include <stdexcept>

namespace laylearn {
namespace {

BallPercept frame(double t, double distance) {
  BallPercept p;
  p.time_s = t;
  p.seen = p.valid = true;
  p.ball.distance_mm = distance;
  return p;
}

TEST(PerceptDelay, HandsAFrameOverOnlyOnceItsLatencyHasElapsed) {
  PerceptDelay d(0.065);
  d.push(frame(0.0, 500));
  EXPECT_FALSE(d.ready(0.000).has_value());
  EXPECT_FALSE(d.ready(0.064).has_value());
  const auto p = d.ready(0.065);
  ASSERT_TRUE(p.has_value());
  EXPECT_EQ(p->ball.distance_mm, 500);
  EXPECT_FALSE(d.ready(0.070).has_value());  // handed over once
}

TEST(PerceptDelay, KeepsTwoFramesInFlightAtThirtyHertzAndGivesTheNewestReadyOne) {
  // At 30 frames/s and 65 ms, the frame exposed at 0 acts at 65 ms, the one at 33.3 ms at
  // 98.3 ms: while one acts the next two are still in the pipeline.
  PerceptDelay d(0.065);
  const double period = 1.0 / 30;
  d.push(frame(0 * period, 400));
  d.push(frame(1 * period, 390));
  d.push(frame(2 * period, 380));
  const auto a = d.ready(0.066);
  ASSERT_TRUE(a.has_value());
  EXPECT_EQ(a->ball.distance_mm, 400);
  const auto b = d.ready(0.2);  // both later frames ready: the newer wins
  ASSERT_TRUE(b.has_value());
  EXPECT_EQ(b->ball.distance_mm, 380);
}

TEST(PerceptDelay, ZeroLatencyActsOnTheFrameAtOnceAndClearForgetsTheQueue) {
  PerceptDelay d(0);
  d.push(frame(1.0, 300));
  EXPECT_TRUE(d.ready(1.0).has_value());
  PerceptDelay e(0.065);
  e.push(frame(1.0, 300));
  e.clear();
  EXPECT_FALSE(e.ready(5.0).has_value());
  EXPECT_THROW(PerceptDelay(-0.01), std::invalid_argument);
}

}  // namespace
}  // namespace laylearn
