#include "robot/pose_filter.hpp"

#include <cmath>
#include <numbers>

namespace laylearn {

const Pose2D& PoseFilter::update(const Pose2D& e, double dt) {
  constexpr double kRad = std::numbers::pi / 180.0;
  const double c = std::cos(e.heading_deg * kRad), s = std::sin(e.heading_deg * kRad);
  if (!started_) {
    pose_ = e;
    cos_ = c;
    sin_ = s;
    started_ = true;
    return pose_;
  }
  const double a = 1.0 - std::exp(-dt / tau_);
  pose_.x_mm += a * (e.x_mm - pose_.x_mm);
  pose_.y_mm += a * (e.y_mm - pose_.y_mm);
  cos_ += a * (c - cos_);
  sin_ += a * (s - sin_);
  pose_.heading_deg = std::atan2(sin_, cos_) / kRad;
  return pose_;
}

}  // namespace laylearn
