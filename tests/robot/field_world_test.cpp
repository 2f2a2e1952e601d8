// The field model: its parts, and agreement between field.xml and field/geometry.hpp.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <limits>
#include <optional>
#include <string>

#include <unistd.h>

#include "perception_test_support.hpp"
#include "field/geometry.hpp"

namespace laylearn {
namespace {

using test::kDeg;

TEST(FieldModel, LoadsWithTheNamedPartsOfThe2004Field) {
  auto m = test::load_model("models/field/field_only.xml");
  ASSERT_TRUE(m);
  for (const char* g :
       {"carpet", "ball", "wall_ypos", "wall_yneg", "wall_xpos_ypos", "wall_xneg_yneg",
        "wall_corner_xpos_ypos", "wall_goal_yellow_back", "wall_goal_blue_roof",
        "beacon_pink_yellow_top", "beacon_green_pink_bottom", "beacon_blue_pink_post"}) {
    EXPECT_GE(mj_name2id(m.get(), mjOBJ_GEOM, g), 0) << g;
  }
  // Carpet: 4.40 x 2.90 m drawn, at the world origin.
  const int carpet = test::id_of(m.get(), mjOBJ_GEOM, "carpet");
  EXPECT_DOUBLE_EQ(m->geom_size[3 * carpet], 2.2);
  EXPECT_DOUBLE_EQ(m->geom_size[3 * carpet + 1], 1.45);
  EXPECT_EQ(m->opt.timestep, 0.002);
  EXPECT_EQ(m->opt.cone, mjCONE_ELLIPTIC);
}

// Distance along a ground-plane ray to the first wall segment it meets.
std::optional<double> ray_to_segments(double x, double y, double dx, double dy) {
  std::optional<double> best;
  for (const auto& s : field_wall_segments()) {
    const double ex = s.b[0] - s.a[0], ey = s.b[1] - s.a[1];
    const double den = dx * ey - dy * ex;
    if (std::abs(den) < 1e-12) continue;
    const double t = ((s.a[0] - x) * ey - (s.a[1] - y) * ex) / den;
    const double u = ((s.a[0] - x) * dy - (s.a[1] - y) * dx) / den;
    if (t > 0 && u >= -1e-9 && u <= 1 + 1e-9 && (!best || t < *best)) best = t;
  }
  return best;
}

TEST(FieldModel, WallsInTheModelAreWhereFieldGeometrySaysTheyAre) {
  auto m = test::load_model("models/field/field_only.xml");
  ASSERT_TRUE(m);
  test::DataPtr d(mj_makeData(m.get()));
  mj_forward(m.get(), d.get());
  const int ball = test::id_of(m.get(), mjOBJ_BODY, "ball");
  const double points[][2] = {{0, 0},      {1900, 1200},   {-2000, 0.0},
                              {2350, 100}, {-1500, -1300}, {500, -200}};
  int compared = 0;
  for (const auto& p : points) {
    ASSERT_TRUE(inside_field(p[0], p[1]));
    for (int k = 0; k < 90; ++k) {
      const double a = (k * 4.0 + 1.0) / kDeg;
      const mjtNum from[3] = {p[0] / 1000, p[1] / 1000, 0.05};
      const mjtNum dir[3] = {std::cos(a), std::sin(a), 0};
      int geom = -1;
      const double hit = mj_ray(m.get(), d.get(), from, dir, nullptr, 1, ball, &geom);
      const auto expected = ray_to_segments(p[0], p[1], std::cos(a), std::sin(a));
      ASSERT_TRUE(expected.has_value());
      ASSERT_GE(geom, 0);
      EXPECT_NEAR(hit * 1000, *expected, 0.5)
          << "from " << p[0] << "," << p[1] << " at " << a * kDeg << " deg, hit "
          << mj_id2name(m.get(), mjOBJ_GEOM, geom);
      EXPECT_EQ(std::string(mj_id2name(m.get(), mjOBJ_GEOM, geom)).rfind("wall_", 0), 0u);
      ++compared;
    }
  }
  EXPECT_EQ(compared, 6 * 90);
}

// models/scene.xml needs the robot file (branch `robot`); its own settings are checked here
// with a stand-in robot written to a temporary copy of models/. The stand-in has its own
// defaults and assets, as the real one will, to show that the fragments combine.
TEST(Scene, LoadsWithAStandInRobotAndKeepsTheSimulationSettings) {
  namespace fs = std::filesystem;
  const fs::path src = fs::path(LAYLEARN_SOURCE_DIR) / "models";
  const fs::path dir = fs::temp_directory_path() / ("laylearn_scene_" + std::to_string(::getpid()));
  fs::create_directories(dir / "field");
  fs::create_directories(dir / "ers7");
  // The scene without its keyframe: the stand-in robot has fewer joints than the ERS-7 the
  // keyframe poses.
  std::string scene;
  {
    std::ifstream in(src / "scene.xml");
    scene.assign(std::istreambuf_iterator<char>(in), {});
  }
  const std::size_t key = scene.find("<keyframe>"), key_end = scene.find("</keyframe>");
  ASSERT_NE(key, std::string::npos);
  ASSERT_NE(key_end, std::string::npos);
  scene.erase(key, key_end + std::string("</keyframe>").size() - key);
  std::ofstream(dir / "scene.xml") << scene;
  for (const char* f : {"field.xml", "ball_class.xml"})
    fs::copy_file(src / "field" / f, dir / "field" / f, fs::copy_options::overwrite_existing);
  std::ofstream(dir / "ers7" / "ers7.xml")
      << "<mujoco model=\"stand_in\"><default><default class=\"ers7_leg\"><geom type=\"capsule\" "
         "size=\"0.01 0.02\"/></default></default><asset><material name=\"ers7_white\"/></asset>"
         "<worldbody><body name=\"torso\" pos=\"0 0 0.2\"><freejoint/>"
         "<geom type=\"box\" size=\"0.1 0.06 0.04\" mass=\"1.6\"/>"
         "<geom class=\"ers7_leg\" material=\"ers7_white\"/><site name=\"camera\"/></body>"
         "</worldbody></mujoco>";
  char error[1000] = "";
  mjModel* m = mj_loadXML((dir / "scene.xml").c_str(), nullptr, error, sizeof error);
  fs::remove_all(dir);
  ASSERT_NE(m, nullptr) << error;
  EXPECT_EQ(m->opt.timestep, 0.002);
  EXPECT_EQ(m->opt.cone, mjCONE_ELLIPTIC);
  EXPECT_GE(mj_name2id(m, mjOBJ_GEOM, "carpet"), 0);
  EXPECT_GE(mj_name2id(m, mjOBJ_BODY, "ball"), 0);
  EXPECT_GE(mj_name2id(m, mjOBJ_SITE, "camera"), 0);
  mj_deleteModel(m);
}

}  // namespace
}  // namespace laylearn
