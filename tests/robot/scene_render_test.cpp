// Pictures of the field scene (robot/scene_render.hpp): the right size, the ball where the
// camera sees it, and rendering leaves the simulation untouched.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>

#include "core/errors.hpp"
#include "robot/robot.hpp"
#include "robot/scene_render.hpp"

namespace laylearn {
namespace {

std::shared_ptr<const RobotModel> field_scene() {
  static const auto m = RobotModel::load(default_scene_path());
  return m;
}

// The ball's colour (models/field/ball_class.xml rgba 1 0.45 0.05, lit): strongly red, some
// green, almost no blue. The carpet, lines, walls and robot are nowhere near it.
bool orange(const std::uint8_t* p) { return p[0] > 150 && p[1] > 40 && p[1] < 150 && p[2] < 60; }

struct Blob {
  int pixels = 0;
  double x = 0, y = 0;  // centroid, pixels from the top-left corner
};

Blob orange_blob(const std::vector<std::uint8_t>& rgb, int w, int h) {
  Blob b;
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x)
      if (orange(&rgb[(static_cast<std::size_t>(y) * w + x) * 3])) {
        ++b.pixels;
        b.x += x;
        b.y += y;
      }
  if (b.pixels > 0) {
    b.x /= b.pixels;
    b.y /= b.pixels;
  }
  return b;
}

TEST(SceneRender, TheHeadCameraSeesABallAheadInTheImageCentreAndNotOneBehind) {
  Robot robot(field_scene());
  SceneRenderer renderer(robot.robot_model(), 208, 160);  // the ERS-7 camera's image size
  // The standing camera looks about level, 45.2 deg high: a ball nearer than about 0.4 m lies
  // below its view, one 0.7 m ahead in the lower half.
  robot.reset(-1000, 0, 0, default_stance(), -300, 0);
  const auto ahead = renderer.render(robot, RenderView{RenderView::Kind::head});
  ASSERT_EQ(ahead.size(), 208u * 160 * 3);
  const Blob b = orange_blob(ahead, 208, 160);
  // An 84 mm ball about 0.65 m from the camera spans about 7.4 deg of the 45.2 deg vertical
  // field: a disc of some 26 px across (530 pixels), on the image's vertical midline, below the
  // horizon (the image's middle row).
  EXPECT_GT(b.pixels, 250);
  EXPECT_LT(b.pixels, 1000);
  EXPECT_NEAR(b.x, 104, 4);
  EXPECT_GT(b.y, 80);
  // Placed to the robot's left, it moves left in the picture.
  robot.reset(-1000, 0, 0, default_stance(), -300, 120);
  const Blob left = orange_blob(renderer.render(robot, RenderView{RenderView::Kind::head}), 208, 160);
  EXPECT_GT(left.pixels, 250);
  EXPECT_LT(left.x, b.x - 20);
  robot.reset(-1000, 0, 0, default_stance(), -1600, 0);
  EXPECT_EQ(orange_blob(renderer.render(robot, RenderView{RenderView::Kind::head}), 208, 160).pixels, 0);
}

TEST(SceneRender, TheFollowViewShowsTheRobotAndTheBallOnTheCarpet) {
  Robot robot(field_scene());
  SceneRenderer renderer(robot.robot_model(), 320, 240);
  robot.reset(-1000, 0, 90, default_stance(), -1000, 350);  // facing +y, the ball ahead
  const auto rgb = renderer.render(robot, RenderView{});
  ASSERT_EQ(rgb.size(), 320u * 240 * 3);
  EXPECT_GT(orange_blob(rgb, 320, 240).pixels, 50);
  // The bottom row looks down at the carpet near the robot: green dominates.
  int green = 0;
  for (int x = 0; x < 320; ++x) {
    const std::uint8_t* p = &rgb[(239u * 320 + x) * 3];
    green += (p[1] > p[0] + 20 && p[1] > p[2] + 20) ? 1 : 0;
  }
  EXPECT_GT(green, 200);
}

TEST(SceneRender, RenderingChangesNothingInTheSimulation) {
  Robot plain(field_scene()), rendered(field_scene());
  SceneRenderer renderer(rendered.robot_model(), 64, 48);
  for (Robot* r : {&plain, &rendered}) r->reset(-1000, 0, 0, default_stance(), -700, 50);
  JointAngles targets = default_stance();
  for (int frame = 0; frame < 40; ++frame) {
    targets.deg[0] = 10 * std::sin(frame * 0.3);
    for (Robot* r : {&plain, &rendered}) {
      r->set_targets_deg(targets);
      r->step_frame();
    }
    renderer.render(rendered, RenderView{frame % 2 ? RenderView::Kind::head : RenderView::Kind::follow});
  }
  const mjModel* m = plain.model();
  EXPECT_EQ(std::memcmp(plain.data()->qpos, rendered.data()->qpos, sizeof(mjtNum) * m->nq), 0);
  EXPECT_EQ(std::memcmp(plain.data()->qvel, rendered.data()->qvel, sizeof(mjtNum) * m->nv), 0);
}

TEST(SceneRender, ASizeBeyondTheOffscreenBufferIsAnInputError) {
  EXPECT_THROW(SceneRenderer(*field_scene(), 0, 100), InputError);
  EXPECT_THROW(SceneRenderer(*field_scene(), 4000, 100), InputError);
  try {
    SceneRenderer(*field_scene(), 1281, 960);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("1..1280"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("1281 x 960"), std::string::npos) << e.what();
  }
  EXPECT_EQ(render_view_kind("head", "camera"), RenderView::Kind::head);
  EXPECT_THROW(render_view_kind("top", "camera"), InputError);
}

}  // namespace
}  // namespace laylearn
