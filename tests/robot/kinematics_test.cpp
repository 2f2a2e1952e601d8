// Leg and head kinematics: the MJCF (through MuJoCo's own mj_kinematics) against the Tekkotsu
// chain of facts section 6 worked by hand, the analytic FK against MuJoCo, IK round trips.
#include <gtest/gtest.h>

#include "core/rng.hpp"
#include "robot/kinematics.hpp"
#include "robot/mujoco_fk.hpp"

namespace laylearn {
namespace {

std::shared_ptr<const RobotModel> scene() {
  static const auto m = RobotModel::load(flat_scene_path());
  return m;
}

void expect_near(const Vec3mm& got, const Vec3mm& want, double tol, const std::string& what) {
  EXPECT_NEAR(got.x, want.x, tol) << what << " x";
  EXPECT_NEAR(got.y, want.y, tol) << what << " y";
  EXPECT_NEAR(got.z, want.z, tol) << what << " z";
}

JointAngles pose(std::initializer_list<std::pair<JointId, double>> set) {
  JointAngles a = zero_pose();
  for (const auto& [j, v] : set) a[j] = v;
  return a;
}

// Hand-worked from the chain: J1/J2 at (+-65, +-62.5, 0); knee at (+-9, +-4.7, -69.5) from J2;
// knee to foot front (-5.03, 0, -65.24), hind (+13.53, 0, -66.28) (65.434 mm at -4.4088 deg,
// 67.647 mm at -11.537 deg). At zero: LF (68.97, 67.2, -134.74), LH (-60.47, 67.2, -135.78).
TEST(MujocoFk, ZeroPoseMatchesTheTekkotsuChain) {
  MujocoFk fk(scene());
  const BodyFrameFk r = fk.compute(zero_pose());
  expect_near(r.feet_mm[index(Leg::LF)], {68.97, 67.2, -134.74}, 0.01, "LF");
  expect_near(r.feet_mm[index(Leg::RF)], {68.97, -67.2, -134.74}, 0.01, "RF");
  expect_near(r.feet_mm[index(Leg::LH)], {-60.47, 67.2, -135.78}, 0.01, "LH");
  expect_near(r.feet_mm[index(Leg::RH)], {-60.47, -67.2, -135.78}, 0.01, "RH");
  // Camera: tilt1 (67.5, 0, 19.5), nod axis 80 above, camera 81.06 forward, 14.6 below.
  expect_near(r.camera_mm, {148.56, 0, 84.9}, 0.01, "camera");
  expect_near(r.camera_axis, {1, 0, 0}, 1e-9, "optical axis");
}

TEST(MujocoFk, PosesWorkedByHandMatchWithin1mm) {
  MujocoFk fk(scene());
  // LF rotator +90: the leg points forward; knee (65+69.5, 67.2, 9), foot 65.24 further forward
  // and 5.03 down.
  expect_near(fk.compute(pose({{JointId::LF_rotator, 90}})).feet_mm[index(Leg::LF)],
              {199.74, 67.2, 3.97}, 1.0, "LF rotator 90");
  // LF elevator +90: the leg points out to the left; knee (74, 62.5+69.5, 4.7).
  expect_near(fk.compute(pose({{JointId::LF_elevator, 90}})).feet_mm[index(Leg::LF)],
              {68.97, 197.24, 4.7}, 1.0, "LF elevator 90");
  // LF knee +90: the shin points forward from the knee at (74, 67.2, -69.5).
  expect_near(fk.compute(pose({{JointId::LF_knee, 90}})).feet_mm[index(Leg::LF)],
              {139.24, 67.2, -74.53}, 1.0, "LF knee 90");
  // LH rotator +90: the leg points backward; knee (-134.5, 67.2, 9).
  expect_near(fk.compute(pose({{JointId::LH_rotator, 90}})).feet_mm[index(Leg::LH)],
              {-200.78, 67.2, -4.53}, 1.0, "LH rotator 90");
  // RH elevator +90: out to the right; knee (-74, -132, 4.7).
  expect_near(fk.compute(pose({{JointId::RH_elevator, 90}})).feet_mm[index(Leg::RH)],
              {-60.47, -198.28, 4.7}, 1.0, "RH elevator 90");
  // RF knee +90 mirrors LF knee +90.
  expect_near(fk.compute(pose({{JointId::RF_knee, 90}})).feet_mm[index(Leg::RF)],
              {139.24, -67.2, -74.53}, 1.0, "RF knee 90");
  // Pan +90: the head turns about the vertical through tilt1; camera (67.5, 81.06, 84.9).
  BodyFrameFk pan = fk.compute(pose({{JointId::neck_pan, 90}}));
  expect_near(pan.camera_mm, {67.5, 81.06, 84.9}, 1.0, "camera pan 90");
  expect_near(pan.camera_axis, {0, 1, 0}, 1e-6, "axis pan 90");
  // Tilt -45, nod +45: the neck leans 45 deg forward, the head is level again:
  // nod axis (67.5 + 80 sin 45, 0, 19.5 + 80 cos 45) = (124.07, 0, 76.07).
  BodyFrameFk lean = fk.compute(pose({{JointId::neck_tilt, -45}, {JointId::head_nod, 45}}));
  expect_near(lean.camera_mm, {205.13, 0, 61.47}, 1.0, "camera tilt -45 nod 45");
  expect_near(lean.camera_axis, {1, 0, 0}, 1e-6, "axis tilt -45 nod 45");
  // Tilt -75, nod -15: head pitched 90 deg down; nod axis (67.5 + 80 sin 75, 0, 19.5 + 80 cos 75)
  // = (144.77, 0, 40.21); camera 14.6 behind and 81.06 below it.
  BodyFrameFk down = fk.compute(pose({{JointId::neck_tilt, -75}, {JointId::head_nod, -15}}));
  expect_near(down.camera_mm, {130.17, 0, -40.85}, 1.0, "camera looking down");
  expect_near(down.camera_axis, {0, 0, -1}, 1e-6, "axis looking down");
}

TEST(MujocoFk, TheRenderingCameraLooksAlongTheCameraSitesXWithZUp) {
  const auto m = scene();
  mjData* d = mj_makeData(m->model());
  d->qpos[m->qpos_adr(JointId::neck_pan)] = 0.4;
  d->qpos[m->qpos_adr(JointId::neck_tilt)] = -0.5;
  mj_kinematics(m->model(), d);
  mj_camlight(m->model(), d);
  const mjtNum* c = d->cam_xmat + 9 * m->camera_id();     // columns: camera x, y, z in the world
  const mjtNum* s = d->site_xmat + 9 * m->camera_site();  // columns: site x, y, z
  for (int row = 0; row < 3; ++row) {
    EXPECT_NEAR(-c[3 * row + 2], s[3 * row + 0], 1e-9) << "MuJoCo cameras look along -z";
    EXPECT_NEAR(c[3 * row + 1], s[3 * row + 2], 1e-9) << "image up is the site's z";
    EXPECT_NEAR(d->cam_xpos[3 * m->camera_id() + row], d->site_xpos[3 * m->camera_site() + row],
                1e-12);
  }
  EXPECT_NEAR(m->model()->cam_fovy[m->camera_id()], 45.2, 1e-9);
  mj_deleteData(d);
}

TEST(JointSigns, LegsMoveTheWayTheTekkotsuConventionSays) {
  MujocoFk fk(scene());
  const BodyFrameFk zero = fk.compute(zero_pose());
  for (Leg leg : kLegs) {
    const Vec3mm z0 = zero.feet_mm[index(leg)];
    const double fore = is_front(leg) ? 1 : -1, side = is_left(leg) ? 1 : -1;
    const std::string n(leg_name(leg));
    const Vec3mm rot = fk.compute(pose({{leg_joint(leg, 0), 10}})).feet_mm[index(leg)];
    EXPECT_GT(fore * (rot.x - z0.x), 10) << n << ": + rotator swings the leg away from the body";
    const Vec3mm ele = fk.compute(pose({{leg_joint(leg, 1), 10}})).feet_mm[index(leg)];
    EXPECT_GT(side * (ele.y - z0.y), 10) << n << ": + elevator lifts the leg out sideways";
    // (The hind leg is straightest at knee 18.9 deg, so a small + knee first lengthens it.)
    const Vec3mm knee = fk.compute(pose({{leg_joint(leg, 2), 60}})).feet_mm[index(leg)];
    EXPECT_GT(fore * (knee.x - z0.x), 10) << n << ": + knee moves the paw away from the body";
    EXPECT_GT(knee.z, z0.z) << n << ": + knee bends the leg (the paw rises)";
  }
  EXPECT_GT(fk.compute(pose({{JointId::neck_tilt, -20}})).camera_axis.z, -1.0);
  EXPECT_LT(fk.compute(pose({{JointId::neck_tilt, -20}})).camera_axis.z, -0.3)
      << "- tilt looks down";
  EXPECT_GT(fk.compute(pose({{JointId::head_nod, 20}})).camera_axis.z, 0.3) << "+ nod looks up";
  EXPECT_GT(fk.compute(pose({{JointId::neck_pan, 20}})).camera_axis.y, 0.3) << "+ pan looks left";
}

LegAngles random_leg_angles(Rng& rng, Leg leg) {
  const JointInfo& r = joint_info(leg_joint(leg, 0));
  const JointInfo& e = joint_info(leg_joint(leg, 1));
  const JointInfo& k = joint_info(leg_joint(leg, 2));
  return {rng.uniform(r.lower_deg, r.upper_deg), rng.uniform(e.lower_deg, e.upper_deg),
          rng.uniform(k.lower_deg, k.upper_deg)};
}

TEST(LegKinematics, AnalyticFkAgreesWithMujocoOnRandomPoses) {
  MujocoFk fk(scene());
  Rng rng{Seed(7)};
  for (int i = 0; i < 200; ++i) {
    JointAngles a = zero_pose();
    for (Leg leg : kLegs) {
      const LegAngles l = random_leg_angles(rng, leg);
      a[leg_joint(leg, 0)] = l.rotator_deg;
      a[leg_joint(leg, 1)] = l.elevator_deg;
      a[leg_joint(leg, 2)] = l.knee_deg;
    }
    const BodyFrameFk r = fk.compute(a);
    for (Leg leg : kLegs)
      expect_near(leg_fk(leg, {a[leg_joint(leg, 0)], a[leg_joint(leg, 1)], a[leg_joint(leg, 2)]}),
                  r.feet_mm[index(leg)], 1e-3, std::string(leg_name(leg)));
  }
}

TEST(LegKinematics, IkThenMujocoFkReturnsTheTargetWithinATenthOfAMillimetre) {
  MujocoFk fk(scene());
  Rng rng{Seed(11)};
  int solved = 0;
  for (int i = 0; i < 500; ++i) {
    for (Leg leg : kLegs) {
      const Vec3mm target = leg_fk(leg, random_leg_angles(rng, leg));
      const IkResult r = leg_ik(leg, target);
      ASSERT_TRUE(r.ok()) << r.message;
      for (int k = 0; k < 3; ++k) {
        const double v = k == 0   ? r.angles.rotator_deg
                         : k == 1 ? r.angles.elevator_deg
                                  : r.angles.knee_deg;
        EXPECT_TRUE(within_limits(leg_joint(leg, k), v, 1e-6))
            << joint_name(leg_joint(leg, k)) << " " << v;
      }
      JointAngles a = zero_pose();
      a[leg_joint(leg, 0)] = r.angles.rotator_deg;
      a[leg_joint(leg, 1)] = r.angles.elevator_deg;
      a[leg_joint(leg, 2)] = r.angles.knee_deg;
      expect_near(fk.compute(a).feet_mm[index(leg)], target, 0.1, std::string(leg_name(leg)));
      ++solved;
    }
  }
  EXPECT_EQ(solved, 2000);
}

TEST(LegKinematics, IkPrefersTheNormallyBentKneeAndRecoversTheStance) {
  // A foot 112 mm under J1 is reachable with the knee bent either way; the + bend is chosen.
  const IkResult r = leg_ik(Leg::LF, {65, 67.2, -112});
  ASSERT_TRUE(r.ok()) << r.message;
  EXPECT_GT(r.angles.knee_deg, 11.8);  // the front leg is straightest at knee 11.79 deg
  EXPECT_NEAR(r.angles.elevator_deg, 0.0, 1e-6);
  const Vec3mm back = leg_fk(Leg::LF, r.angles);
  expect_near(back, {65, 67.2, -112}, 1e-9, "LF");
}

TEST(LegKinematics, UnreachableTargetsAreRefusedWithAReason) {
  const IkResult far = leg_ik(Leg::LF, {65, 67.2, -300});
  EXPECT_EQ(far.status, IkStatus::too_far);
  EXPECT_NE(far.message.find("reaches at most"), std::string::npos) << far.message;
  const IkResult close = leg_ik(Leg::RH, {-65, -62.5, -5});
  EXPECT_EQ(close.status, IkStatus::too_close);
  // Straight above the shoulder: reachable in length, but only with the rotator near 180 deg.
  const IkResult above = leg_ik(Leg::LF, {65, 67.2, 130});
  EXPECT_EQ(above.status, IkStatus::joint_limits) << above.message;
  const IkResult nan = leg_ik(Leg::LH, {std::nan(""), 0, 0});
  EXPECT_FALSE(nan.ok());
  for (const IkResult* r : {&far, &close, &above, &nan}) {
    EXPECT_FALSE(r->ok());
    EXPECT_FALSE(r->message.empty());
  }
}

// The walk engine's bisection asks leg_reachable at every step and solves the angles once, at the
// last reachable point: the same points and the same angles as asking leg_ik each time, provided
// leg_reachable decides exactly as leg_ik does. Checked on a grid through each leg's whole reach
// and past it (too far, too close, too far to the side, joint limits).
TEST(LegKinematics, ReachableIsExactlyWhetherTheIkSucceeds) {
  std::size_t reachable = 0, refused = 0;
  for (Leg leg : kLegs) {
    const LegGeometry& g = leg_geometry(leg);
    for (double dx = -160; dx <= 160; dx += 4.1) {
      for (double dy = -100; dy <= 100; dy += 5.3) {
        for (double dz = -170; dz <= 140; dz += 3.7) {
          const Vec3mm p{g.j1.x + dx, g.j1.y + dy, g.j1.z + dz};
          const bool ok = leg_ik(leg, p, false).ok();
          ASSERT_EQ(leg_reachable(leg, p), ok)
              << leg_name(leg) << " " << p.x << " " << p.y << " " << p.z;
          ++(ok ? reachable : refused);
        }
      }
    }
  }
  // Both kinds are well represented (the grid spans the reach boundary).
  EXPECT_GT(reachable, 10000u);
  EXPECT_GT(refused, 10000u);
}

}  // namespace
}  // namespace laylearn
