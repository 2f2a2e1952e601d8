#include "robot/scene_render.hpp"

#include <GL/osmesa.h>
#include <mujoco/mujoco.h>

#include <algorithm>
#include <stdexcept>

#include "core/errors.hpp"
#include "robot/model.hpp"
#include "robot/robot.hpp"

namespace laylearn {

RenderView::Kind render_view_kind(const std::string& name, const std::string& key) {
  if (name == "follow") return RenderView::Kind::follow;
  if (name == "head") return RenderView::Kind::head;
  throw InputError("", key, "follow or head", "'" + name + "'");
}

struct SceneRenderer::Impl {
  const RobotModel* model = nullptr;
  int width = 0, height = 0;
  OSMesaContext gl = nullptr;
  std::vector<unsigned char> gl_buffer;  // the context's own (unused) default framebuffer
  mjvScene scene;
  mjvOption option;
  mjrContext context;
  std::vector<std::uint8_t> flipped;

  void make_current() {
    if (!OSMesaMakeCurrent(gl, gl_buffer.data(), GL_UNSIGNED_BYTE, width, height))
      throw std::runtime_error("rendering: Mesa could not make its OpenGL context current");
  }
};

SceneRenderer::SceneRenderer(const RobotModel& model, int width, int height)
    : impl_(std::make_unique<Impl>()) {
  const mjModel* m = model.model();
  const int max_w = m->vis.global.offwidth, max_h = m->vis.global.offheight;
  if (width < 1 || height < 1 || width > max_w || height > max_h) {
    throw InputError(model.path(), "render size",
                     "a width of 1.." + std::to_string(max_w) + " and a height of 1.." +
                         std::to_string(max_h) + " pixels (<visual><global offwidth/offheight>)",
                     std::to_string(width) + " x " + std::to_string(height));
  }
  Impl& r = *impl_;
  r.model = &model;
  r.width = width;
  r.height = height;
  r.gl = OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 0, nullptr);
  if (r.gl == nullptr)
    throw std::runtime_error("rendering: Mesa's OSMesaCreateContextExt made no OpenGL context");
  r.gl_buffer.resize(static_cast<std::size_t>(width) * height * 4);
  try {
    r.make_current();
  } catch (...) {
    OSMesaDestroyContext(r.gl);
    throw;
  }
  mjv_defaultScene(&r.scene);
  mjv_defaultOption(&r.option);
  mjr_defaultContext(&r.context);
  mjv_makeScene(m, &r.scene, 2000);
  mjr_makeContext(m, &r.context, mjFONTSCALE_100);
  mjr_setBuffer(mjFB_OFFSCREEN, &r.context);
}

SceneRenderer::~SceneRenderer() {
  Impl& r = *impl_;
  OSMesaMakeCurrent(r.gl, r.gl_buffer.data(), GL_UNSIGNED_BYTE, r.width, r.height);
  mjr_freeContext(&r.context);
  mjv_freeScene(&r.scene);
  OSMesaMakeCurrent(nullptr, nullptr, 0, 0, 0);  // released first, or Mesa keeps its framebuffer
  OSMesaDestroyContext(r.gl);
}

int SceneRenderer::width() const { return impl_->width; }
int SceneRenderer::height() const { return impl_->height; }

std::vector<std::uint8_t> SceneRenderer::render(Robot& robot, const RenderView& view) {
  Impl& r = *impl_;
  if (robot.model() != r.model->model())
    throw std::logic_error("SceneRenderer::render: the robot simulates in another model");
  r.make_current();
  mjr_setBuffer(mjFB_OFFSCREEN, &r.context);
  mjvCamera camera;
  mjv_defaultCamera(&camera);
  if (view.kind == RenderView::Kind::head) {
    camera.type = mjCAMERA_FIXED;
    camera.fixedcamid = r.model->camera_id();
  } else {
    const TorsoPose p = robot.torso_pose();
    camera.type = mjCAMERA_FREE;
    camera.lookat[0] = p.x_mm / 1000;
    camera.lookat[1] = p.y_mm / 1000;
    camera.lookat[2] = p.z_mm / 1000;
    camera.distance = view.distance_m;
    // MuJoCo's azimuth is the direction the camera looks; the view's is where it stands.
    camera.azimuth = p.heading_deg + view.azimuth_deg + 180;
    camera.elevation = view.elevation_deg;
  }
  mjv_updateScene(robot.model(), robot.data(), &r.option, nullptr, &camera, mjCAT_ALL, &r.scene);
  const mjrRect viewport{0, 0, r.width, r.height};
  mjr_render(viewport, &r.scene, &r.context);
  const std::size_t row = static_cast<std::size_t>(r.width) * 3;
  r.flipped.resize(row * r.height);
  mjr_readPixels(r.flipped.data(), nullptr, viewport, &r.context);
  // OpenGL's rows run bottom up; a picture's top down.
  std::vector<std::uint8_t> out(r.flipped.size());
  for (int y = 0; y < r.height; ++y)
    std::copy_n(r.flipped.data() + static_cast<std::size_t>(r.height - 1 - y) * row, row,
                out.data() + static_cast<std::size_t>(y) * row);
  return out;
}

}  // namespace laylearn
