// The ball on the carpet: mass and inertia, rolling resistance, bounces, containment.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <vector>

#include "perception_test_support.hpp"
#include "field/geometry.hpp"

namespace laylearn {
namespace {

constexpr double kG = 9.81;

struct BallSim {
  test::ModelPtr m = test::load_model("models/field/field_only.xml");
  test::DataPtr d{mj_makeData(m.get())};
  int body = mj_name2id(m.get(), mjOBJ_BODY, "ball");
  int geom = mj_name2id(m.get(), mjOBJ_GEOM, "ball");
  int q = m->jnt_qposadr[mj_name2id(m.get(), mjOBJ_JOINT, "ball_root")];
  int v = m->jnt_dofadr[mj_name2id(m.get(), mjOBJ_JOINT, "ball_root")];
  double r = m->geom_size[3 * geom];

  // The ball on the carpet at (x, y) moving at speed along heading (rad); rolling without
  // slipping if `rolling`, else sliding without spin (as just after a kick).
  void launch(double x, double y, double heading, double speed, bool rolling) {
    mj_resetData(m.get(), d.get());
    test::place_ball(m.get(), d.get(), x, y, r - 1e-4);
    const double vx = speed * std::cos(heading), vy = speed * std::sin(heading);
    d->qvel[v] = vx;
    d->qvel[v + 1] = vy;
    if (rolling) {  // omega = z x v / r for rolling on a plane
      d->qvel[v + 3] = -vy / r;
      d->qvel[v + 4] = vx / r;
    }
    mj_forward(m.get(), d.get());
  }
  double x() const { return d->qpos[q]; }
  double y() const { return d->qpos[q + 1]; }
  double z() const { return d->qpos[q + 2]; }
  double speed() const { return std::hypot(d->qvel[v], d->qvel[v + 1]); }
};

TEST(Ball, IsAFiftyGramHollowShellOfRadius42mm) {
  BallSim s;
  ASSERT_GE(s.body, 0);
  EXPECT_DOUBLE_EQ(s.r, 0.042);
  EXPECT_NEAR(s.m->body_mass[s.body], 0.05, 1e-12);
  const double shell = 2.0 / 3.0 * 0.05 * 0.042 * 0.042;  // thin spherical shell
  for (int i = 0; i < 3; ++i) EXPECT_NEAR(s.m->body_inertia[3 * s.body + i], shell, 1e-8);
  EXPECT_EQ(s.m->geom_condim[s.geom], 6);  // rolling resistance needs condim 6
}

// A ball rolling without slipping against a resisting torque mu_r N (MuJoCo's rolling friction,
// a length) decelerates at a = mu_r g / (r (1 + I / (m r^2))) = 0.6 mu_r g / r for a shell:
// 0.56 m/s^2 with mu_r = 4 mm, in the range of light plastic balls on carpet (about 0.3-1 m/s^2:
// a 1 m/s roll runs about a metre).
TEST(Ball, RolledBallDeceleratesAtTheRollingResistanceRateAndStops) {
  BallSim s;
  const int carpet = mj_name2id(s.m.get(), mjOBJ_GEOM, "carpet");
  const double mu_r =
      std::max(s.m->geom_friction[3 * s.geom + 2], s.m->geom_friction[3 * carpet + 2]);
  const double expected = 0.6 * mu_r * kG / s.r;
  EXPECT_GT(expected, 0.3);
  EXPECT_LT(expected, 1.0);
  s.launch(-1.5, 0, 0, 1.0, true);
  const double x0 = s.x();
  std::vector<std::pair<double, double>> samples;  // (t, v) while the ball rolls steadily
  double stop_time = -1;
  while (s.d->time < 4.0) {
    mj_step(s.m.get(), s.d.get());
    const double speed = s.speed();
    if (s.d->time > 0.1 && speed > 0.2) samples.emplace_back(s.d->time, speed);
    if (stop_time < 0 && speed < 1e-3) stop_time = s.d->time;
  }
  // Least-squares slope of v(t).
  double st = 0, sv = 0, stt = 0, stv = 0;
  for (const auto& [t, speed] : samples) st += t, sv += speed, stt += t * t, stv += t * speed;
  const double n = static_cast<double>(samples.size());
  const double slope = (n * stv - st * sv) / (n * stt - st * st);
  EXPECT_NEAR(-slope, expected, 0.05 * expected);
  std::printf(
      "[ measured ] rolling deceleration %.3f m/s^2 (expected %.3f), stopped after %.2f s, %.3f "
      "m\n",
      -slope, expected, stop_time, s.x() - x0);
  // Stops: v0 / a = 1.8 s of steady deceleration, then the last centimetres creep out over about
  // half a second (the soft contact makes the rolling friction viscous near zero speed).
  ASSERT_GT(stop_time, 0);
  EXPECT_LT(stop_time, 1.0 / expected + 0.8);
  EXPECT_NEAR(s.x() - x0, 1.0 / (2 * expected), 0.05);
  EXPECT_LT(s.speed(), 1e-4);
}

TEST(Ball, LeftAtRestStaysPut) {
  BallSim s;
  s.launch(0.3, -0.4, 0, 0, false);
  for (int i = 0; i < 1000; ++i) mj_step(s.m.get(), s.d.get());
  EXPECT_NEAR(s.x(), 0.3, 1e-4);
  EXPECT_NEAR(s.y(), -0.4, 1e-4);
  EXPECT_NEAR(s.z(), s.r, 5e-4);
}

// A plastic ball off a painted wall: a restitution around one half.
TEST(Ball, BouncesBackOffAWall) {
  BallSim s;
  s.launch(0.5, 1.0, std::numbers::pi / 2, 2.0, true);
  double rebound = 0, deepest = 0;
  while (s.d->time < 1.0) {
    mj_step(s.m.get(), s.d.get());
    rebound = std::min(rebound, s.d->qvel[s.v + 1]);
    deepest = std::max(deepest, s.y());
  }
  std::printf("[ measured ] wall restitution at 2 m/s rolling: %.2f\n", -rebound / 2.0);
  EXPECT_GT(-rebound / 2.0, 0.3);
  EXPECT_LT(-rebound / 2.0, 0.7);
  // The wall's face is at 1.45 m: the ball's centre stops within 3 mm of touching it.
  EXPECT_LT(deepest, 1.45 - s.r + 0.003);
}

// Rolled and kicked hard at walls, corners and goals from many angles: at no step does the
// ball's centre leave the playing side of the walls, nor is it ever over a wall's top where it
// touches one. (A fast ball rolling into a wall climbs it on its topspin and hops back: up to
// about 0.25 m at 5 m/s, as a real ball would; it lands back inside.)
TEST(Ball, NeverLeavesTheField) {
  BallSim s;
  // The fastest kick is 5 m/s; at 2 ms steps that is 10 mm a step against 100 mm walls.
  ASSERT_LE(5.0 * s.m->opt.timestep, 0.1 * field::kWallThicknessMm / 1000.0 + 1e-12);
  const double starts[][2] = {{0, 0}, {1.6, 1.0}, {-1.7, -0.9}, {1.9, 0.1}, {-0.5, 1.3}};
  int runs = 0;
  double max_hop = 0;
  for (const auto& p : starts) {
    for (int k = 0; k < 16; ++k) {
      for (const double speed : {1.5, 3.0, 5.0}) {
        const bool rolling = (k % 2) == 0;
        s.launch(p[0], p[1], (k * 22.5 + 3.0) / test::kDeg, speed, rolling);
        double worst_z = 0, wx = 0, wy = 0, hop = 0;
        bool inside = true;
        while (s.d->time < 3.0 && inside) {
          mj_step(s.m.get(), s.d.get());
          inside = inside_field(s.x() * 1000, s.y() * 1000);
          hop = std::max(hop, s.z());
          const bool at_low_wall =
              std::abs(s.x()) < field::kHalfLengthMm / 1000.0 &&
              distance_to_nearest_wall_mm(s.x() * 1000, s.y() * 1000) < s.r * 1000 + 5;
          if (at_low_wall && s.z() > worst_z) worst_z = s.z(), wx = s.x(), wy = s.y();
        }
        EXPECT_TRUE(inside) << "from " << p[0] << "," << p[1] << " heading " << k * 22.5 + 3
                            << " at " << speed << " m/s left at " << s.x() << "," << s.y();
        max_hop = std::max(max_hop, hop);
        EXPECT_LT(worst_z, field::kWallHeightMm / 1000.0 + s.r)
            << "over a wall's top the walls from " << p[0] << "," << p[1] << " heading "
            << k * 22.5 + 3 << " at " << speed << (rolling ? " rolling" : " sliding") << " at "
            << wx << "," << wy;
        ++runs;
      }
    }
  }
  EXPECT_EQ(runs, 5 * 16 * 3);
  std::printf("[ measured ] highest ball centre over %d hard rolls: %.0f mm\n", runs,
              max_hop * 1000);
}

}  // namespace
}  // namespace laylearn
