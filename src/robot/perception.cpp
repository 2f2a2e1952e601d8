#include "robot/perception.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

#include "robot/localisation.hpp"

namespace laylearn {
namespace {

constexpr double kDeg = 180.0 / std::numbers::pi;

std::array<double, 3> vec3(const mjtNum* p) { return {p[0], p[1], p[2]}; }

// Rounds an image coordinate to the centre of the pixel it falls in. The image has an even
// number of pixels each way, so pixel centres sit at +-0.5, +-1.5, ... from the optical axis.
double to_pixel_centre(double u) { return std::floor(u) + 0.5; }

}  // namespace

ImageBlob clip_blob_to_image(double u, double v, double diameter, int width_px, int height_px) {
  const double r = 0.5 * diameter, half_w = 0.5 * width_px, half_h = 0.5 * height_px;
  // The disc's widest chord inside the band |y| <= half_h lies at the row nearest its centre
  // (and likewise for columns), so these are the exact extents of disc and image together.
  const double off_v = std::max(0.0, std::abs(v) - half_h), off_u = std::max(0.0, std::abs(u) - half_w);
  ImageBlob b;
  if (off_v >= r || off_u >= r) {
    b.empty = true;
    return b;
  }
  const double reach_u = std::sqrt(r * r - off_v * off_v), reach_v = std::sqrt(r * r - off_u * off_u);
  const double u0 = std::max(u - reach_u, -half_w), u1 = std::min(u + reach_u, half_w);
  const double v0 = std::max(v - reach_v, -half_h), v1 = std::min(v + reach_v, half_h);
  if (u1 <= u0 || v1 <= v0) {
    b.empty = true;
    return b;
  }
  b.u = 0.5 * (u0 + u1);
  b.v = 0.5 * (v0 + v1);
  b.diameter = std::max(u1 - u0, v1 - v0);
  b.cut = off_u > 0 || off_v > 0 || u - r < -half_w || u + r > half_w || v - r < -half_h ||
          v + r > half_h;
  return b;
}

const char* to_string(Visibility v) {
  switch (v) {
    case Visibility::visible:
      return "visible";
    case Visibility::behind:
      return "behind";
    case Visibility::outside_fov:
      return "outside_fov";
    case Visibility::too_far:
      return "too_far";
    case Visibility::occluded:
      return "occluded";
    case Visibility::missed:
      return "missed";
  }
  return "?";
}

CameraRig find_camera_rig(const mjModel* model, const std::string& camera_site,
                          const std::string& torso_body) {
  CameraRig rig;
  rig.site_id = mj_name2id(model, mjOBJ_SITE, camera_site.c_str());
  if (rig.site_id < 0) throw std::invalid_argument("the model has no site '" + camera_site + "'");
  rig.body_id = model->site_bodyid[rig.site_id];
  rig.torso_body_id = mj_name2id(model, mjOBJ_BODY, torso_body.c_str());
  if (rig.torso_body_id < 0)
    throw std::invalid_argument("the model has no body '" + torso_body + "'");
  return rig;
}

BallPerception::BallPerception(const mjModel* model, CameraRig rig, int ball_body,
                               const CameraSpec& camera, const PerceptionNoise& noise, Rng& rng)
    : model_(model),
      rig_(rig),
      ball_body_(ball_body),
      camera_(camera),
      noise_(noise),
      rng_(&rng),
      focal_px_(camera.focal_px()) {
  if (rig.site_id < 0 || rig.site_id >= model->nsite)
    throw std::invalid_argument("BallPerception: bad camera site id");
  if (rig.body_id < 0 || rig.body_id >= model->nbody)
    throw std::invalid_argument("BallPerception: bad camera body id");
  if (rig.torso_body_id < 0 || rig.torso_body_id >= model->nbody)
    throw std::invalid_argument("BallPerception: bad torso body id");
  if (ball_body <= 0 || ball_body >= model->nbody)
    throw std::invalid_argument("BallPerception: bad ball body id");
  radius_m_ = -1;
  for (int g = 0; g < model->ngeom; ++g) {
    if (model->geom_bodyid[g] == ball_body && model->geom_type[g] == mjGEOM_SPHERE) {
      radius_m_ = model->geom_size[3 * g];
      break;
    }
  }
  if (radius_m_ <= 0)
    throw std::invalid_argument("BallPerception: the ball body has no sphere geom");
}

bool BallPerception::due(double t_s) const {
  return t_s + 1e-9 >= static_cast<double>(next_frame_) * camera_.frame_period_s();
}

void BallPerception::reset() {
  next_frame_ = 0;
  ever_seen_ = false;
  last_ = BallPercept{};
  last_visibility_ = Visibility::too_far;
}

std::array<double, 3> BallPerception::to_camera(const mjData* data,
                                                const std::array<double, 3>& p) const {
  const mjtNum* c = data->site_xpos + 3 * rig_.site_id;
  const mjtNum* R = data->site_xmat + 9 * rig_.site_id;  // row-major; columns are the site axes
  const double d[3] = {p[0] - c[0], p[1] - c[1], p[2] - c[2]};
  std::array<double, 3> out{};
  for (int i = 0; i < 3; ++i) out[i] = R[i] * d[0] + R[3 + i] * d[1] + R[6 + i] * d[2];
  return out;
}

BallPolar BallPerception::polar_from_world(const mjData* data,
                                           const std::array<double, 3>& p) const {
  const mjtNum* t = data->xpos + 3 * rig_.torso_body_id;
  const mjtNum* R = data->xmat + 9 * rig_.torso_body_id;
  const double rx = noise_.reference_x_mm / 1000.0, ry = noise_.reference_y_mm / 1000.0;
  const double ref_x = t[0] + R[0] * rx + R[1] * ry;
  const double ref_y = t[1] + R[3] * rx + R[4] * ry;
  const double yaw = body_yaw_deg(data, rig_.torso_body_id) / kDeg;
  const double dx = p[0] - ref_x, dy = p[1] - ref_y;
  const double fx = std::cos(yaw) * dx + std::sin(yaw) * dy;
  const double fy = -std::sin(yaw) * dx + std::cos(yaw) * dy;
  return {std::atan2(fy, fx) * kDeg, std::hypot(fx, fy) * 1000.0};
}

BallPolar BallPerception::true_ball(const mjData* data) const {
  return polar_from_world(data, vec3(data->xpos + 3 * ball_body_));
}

Visibility BallPerception::visibility(const mjData* data) const {
  const auto ball = vec3(data->xpos + 3 * ball_body_);
  const auto pc = to_camera(data, ball);
  const double dist = std::sqrt(pc[0] * pc[0] + pc[1] * pc[1] + pc[2] * pc[2]);
  if (pc[0] <= 0 || dist <= radius_m_) return Visibility::behind;
  const double diameter_px = 2.0 * focal_px_ * std::tan(std::asin(radius_m_ / dist));
  if (noise_.image_edge_clipping) {
    // Seen while part of the disc is in the frame (a detector sees the pixels it has), and
    // that part makes a blob big enough to be accepted.
    const ImageBlob blob = clip_blob_to_image(focal_px_ * pc[1] / pc[0], focal_px_ * pc[2] / pc[0],
                                              diameter_px, camera_.width_px, camera_.height_px);
    if (blob.empty) return Visibility::outside_fov;
    if (blob.diameter < noise_.min_diameter_px) {
      return diameter_px < noise_.min_diameter_px ? Visibility::too_far : Visibility::outside_fov;
    }
  } else {
    const double half_h = std::tan(0.5 * camera_.fov_horizontal_deg / kDeg);
    const double half_v = std::tan(0.5 * camera_.fov_vertical_deg / kDeg);
    if (std::abs(pc[1] / pc[0]) > half_h || std::abs(pc[2] / pc[0]) > half_v)
      return Visibility::outside_fov;
    if (diameter_px < noise_.min_diameter_px) return Visibility::too_far;
  }
  const mjtNum* c = data->site_xpos + 3 * rig_.site_id;
  const mjtNum from[3] = {c[0], c[1], c[2]};
  const mjtNum dir[3] = {(ball[0] - c[0]) / dist, (ball[1] - c[1]) / dist, (ball[2] - c[2]) / dist};
  int geom = -1;
  // The nearest surface along the ray must be the ball's own: anything else hides it.
  mj_ray(model_, data, from, dir, nullptr, 1, rig_.body_id, &geom);
  if (geom < 0 || model_->geom_bodyid[geom] != ball_body_) return Visibility::occluded;
  return Visibility::visible;
}

BallPercept BallPerception::observe(const mjData* data) {
  const double t = data->time;
  next_frame_ = static_cast<long>(std::floor(t * camera_.frame_rate_hz + 1e-6)) + 1;
  BallPercept out;
  out.time_s = t;
  last_visibility_ = visibility(data);
  if (last_visibility_ == Visibility::visible && rng_->bernoulli(noise_.miss_probability)) {
    last_visibility_ = Visibility::missed;
  }
  if (last_visibility_ == Visibility::visible) {
    const auto pc = to_camera(data, vec3(data->xpos + 3 * ball_body_));
    const double dist = std::sqrt(pc[0] * pc[0] + pc[1] * pc[1] + pc[2] * pc[2]);
    const double sd_px = focal_px_ * std::tan(noise_.bearing_noise_sd_deg / kDeg);
    double u = focal_px_ * pc[1] / pc[0] + rng_->normal(0, sd_px);
    double v = focal_px_ * pc[2] / pc[0] + rng_->normal(0, sd_px);
    double diameter = 2.0 * focal_px_ * std::tan(std::asin(radius_m_ / dist)) +
                      rng_->normal(0, noise_.size_noise_sd_px);
    bool cut = false, empty = false;
    if (noise_.image_edge_clipping) {
      const ImageBlob blob =
          clip_blob_to_image(u, v, diameter, camera_.width_px, camera_.height_px);
      // The centre's noise can carry a ball at the very edge out of the image altogether.
      empty = blob.empty;
      u = blob.u;
      v = blob.v;
      diameter = blob.diameter;
      cut = blob.cut;
    }
    if (noise_.pixel_quantisation) {
      u = to_pixel_centre(u);
      v = to_pixel_centre(v);
      diameter = std::round(diameter);
    }
    if (empty) {
      last_visibility_ = Visibility::outside_fov;
    } else if (diameter < noise_.min_diameter_px) {
      last_visibility_ = Visibility::too_far;  // the blob measured too small to be accepted
    } else {
      const double est = radius_m_ / std::sin(std::atan(diameter / (2.0 * focal_px_)));
      const double n = std::sqrt(1.0 + (u * u + v * v) / (focal_px_ * focal_px_));
      const double dc[3] = {est / n, est * u / focal_px_ / n, est * v / focal_px_ / n};
      const mjtNum* c = data->site_xpos + 3 * rig_.site_id;
      const mjtNum* R = data->site_xmat + 9 * rig_.site_id;
      for (int i = 0; i < 3; ++i) {
        memory_world_[i] = c[i] + R[3 * i] * dc[0] + R[3 * i + 1] * dc[1] + R[3 * i + 2] * dc[2];
      }
      ever_seen_ = true;
      out.seen = true;
      out.valid = true;
      out.frames_since_seen = 0;
      out.ball = polar_from_world(data, memory_world_);
      out.image_azimuth_deg = std::atan2(u, focal_px_) * kDeg;
      out.image_elevation_deg = std::atan2(v, focal_px_) * kDeg;
      out.diameter_px = diameter;
      out.at_image_edge = cut;
      out.camera_distance_mm = est * 1000.0;
      last_ = out;
      return out;
    }
  }
  // Not seen: keep the last estimate (fixed in the world, so it stays right while the robot
  // moves: the robot's own motion is taken as known) for persist_frames frames.
  out.frames_since_seen = last_.frames_since_seen + 1;
  out.valid = ever_seen_ && out.frames_since_seen <= noise_.persist_frames;
  if (ever_seen_) {
    out.ball = polar_from_world(data, memory_world_);
    const auto pc = to_camera(data, memory_world_);
    out.image_azimuth_deg = std::atan2(pc[1], pc[0]) * kDeg;
    out.image_elevation_deg = std::atan2(pc[2], pc[0]) * kDeg;
  }
  last_ = out;
  return out;
}

}  // namespace laylearn
