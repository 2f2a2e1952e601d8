// Self-localisation noise and the field-side helper.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "core/rng.hpp"
#include "perception_test_rig.hpp"
#include "robot/localisation.hpp"

namespace laylearn {
namespace {

TEST(Localisation, TruthIsTheTorsoPoseInMillimetresAndDegrees) {
  test::RigScene s;
  s.pose(0.8, -0.3, 0.15, 135.0);
  Rng rng(Seed(1));
  Localisation loc(s.m.get(), s.rig.torso_body_id, LocalisationNoise{}, rng);
  const Pose2D t = loc.truth(s.d.get());
  EXPECT_NEAR(t.x_mm, 800.0, 1e-9);
  EXPECT_NEAR(t.y_mm, -300.0, 1e-9);
  EXPECT_NEAR(t.heading_deg, 135.0, 1e-9);
}

TEST(Localisation, EstimatesSpreadWithTheStatedStandardDeviations) {
  test::RigScene s;
  s.pose(-1.2, 0.6, 0.15, 170.0);  // near +-180 deg, so the wrap-around is exercised
  LocalisationNoise noise;
  noise.position_sd_mm = 120;
  noise.heading_sd_deg = 8;
  Rng rng(Seed(77));
  Localisation loc(s.m.get(), s.rig.torso_body_id, noise, rng);
  const int n = 20000;
  double sx = 0, sy = 0, sh = 0, sxx = 0, syy = 0, shh = 0;
  for (int i = 0; i < n; ++i) {
    const Pose2D e = loc.estimate(s.d.get());
    ASSERT_GT(e.heading_deg, -180.0);
    ASSERT_LE(e.heading_deg, 180.0);
    const double dx = e.x_mm + 1200, dy = e.y_mm - 600, dh = wrap_deg(e.heading_deg - 170.0);
    sx += dx, sy += dy, sh += dh, sxx += dx * dx, syy += dy * dy, shh += dh * dh;
  }
  // Means within 4 standard errors; spreads within 3% (the sd of a sample sd is sd / sqrt(2n)).
  EXPECT_NEAR(sx / n, 0.0, 4 * 120 / std::sqrt(n));
  EXPECT_NEAR(sy / n, 0.0, 4 * 120 / std::sqrt(n));
  EXPECT_NEAR(sh / n, 0.0, 4 * 8 / std::sqrt(n));
  EXPECT_NEAR(std::sqrt(sxx / n), 120.0, 0.03 * 120);
  EXPECT_NEAR(std::sqrt(syy / n), 120.0, 0.03 * 120);
  EXPECT_NEAR(std::sqrt(shh / n), 8.0, 0.03 * 8);
}

TEST(Localisation, FieldCentreSideIsSeenAlongTheHeading) {
  // At (1000, 0) facing +y the centre lies along -x: on the robot's left.
  EXPECT_EQ(field_centre_side({1000, 0, 90}), Side::left);
  EXPECT_EQ(field_centre_side({1000, 0, -90}), Side::right);
  // At (0, 1000) facing +x (along the near wall) the centre is to the right.
  EXPECT_EQ(field_centre_side({0, 1000, 0}), Side::right);
  EXPECT_EQ(field_centre_side({0, 1000, 180}), Side::left);
  // At (-1500, -1200) the centre lies 38.7 deg from world x: 6.3 deg right of a 45 deg heading.
  EXPECT_EQ(field_centre_side({-1500, -1200, 45}), Side::right);
  EXPECT_EQ(field_centre_side({-1500, -1200, 30}), Side::left);
}

TEST(Localisation, WrapsAnglesIntoTheHalfOpenCircle) {
  EXPECT_DOUBLE_EQ(wrap_deg(190), -170);
  EXPECT_DOUBLE_EQ(wrap_deg(-180), 180);
  EXPECT_DOUBLE_EQ(wrap_deg(180), 180);
  EXPECT_DOUBLE_EQ(wrap_deg(725), 5);
}

TEST(Localisation, RejectsABodyIdOutsideTheModel) {
  test::RigScene s;
  Rng rng(Seed(1));
  EXPECT_THROW(Localisation(s.m.get(), 0, LocalisationNoise{}, rng), std::invalid_argument);
  EXPECT_THROW(Localisation(s.m.get(), s.m->nbody, LocalisationNoise{}, rng),
               std::invalid_argument);
}

}  // namespace
}  // namespace laylearn
