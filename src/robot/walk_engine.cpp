#include "robot/walk_engine.hpp"

#include <algorithm>
#include <cmath>
#include <optional>
#include <stdexcept>

#include "robot/robot.hpp"

namespace laylearn {

namespace {
double approach(double from, double to, double max_step) {
  return from + std::clamp(to - from, -max_step, max_step);
}
Vec3mm vec(const Eigen::Vector3d& v) { return {v.x(), v.y(), v.z()}; }
Eigen::Vector3d eig(const Vec3mm& v) { return {v.x, v.y, v.z}; }
}  // namespace

WalkEngine::WalkEngine(const GaitParams& gait, WalkEngineOptions options) : gait_(gait), options_(options) {
  if (!(gait_.locus_time > 0) || !std::isfinite(gait_.locus_time))
    throw std::invalid_argument("a gait needs locus_time > 0");
  // The default stance's feet are reachable by construction: the fallback target of any leg
  // whose locus point is not.
  const JointAngles s = default_stance();
  for (Leg leg : kLegs) {
    home_mm_[index(leg)] = eig(leg_fk(leg, {s[leg_joint(leg, 0)], s[leg_joint(leg, 1)], s[leg_joint(leg, 2)]}));
    const IkResult h = leg_ik(leg, vec(home_mm_[index(leg)]));
    if (!h.ok()) throw std::logic_error("the walk's home foot position is unreachable: " + h.message);
    home_angles_[index(leg)] = h.angles;
  }
}

void WalkEngine::command(const WalkCommand& cmd) {
  target_ = {std::clamp(cmd.forward, -1.0, 1.0), std::clamp(cmd.turn, -1.0, 1.0),
             std::clamp(cmd.sideways, -1.0, 1.0)};
  stopped_ = false;
  stopping_ = false;
}

void WalkEngine::stop() {
  target_ = {};
  stopping_ = true;
}

double WalkEngine::nominal_speed_mm_s() const {
  const double beta = std::clamp(gait_.ground_fraction, 0.05, 0.95);
  return 10.0 * gait_.locus_length / (beta * gait_.locus_time);
}

LegAngles WalkEngine::solve(Leg leg, const Eigen::Vector3d& target_mm) {
  IkResult r = leg_ik(leg, vec(target_mm), false);
  if (r.ok()) return r.angles;
  // Outside the reach: take the farthest reachable point on the way from the leg's home
  // (reachable) toward the target, found by bisection, and count it. The bisection asks only
  // whether each point is reachable; the angles are solved once, at the last reachable point.
  const Eigen::Vector3d home = home_mm_[index(leg)];
  double lo = 0.0, hi = 1.0;
  std::optional<Vec3mm> edge;
  for (int i = 0; i < 24; ++i) {
    const double mid = 0.5 * (lo + hi);
    const Vec3mm p = vec(home + mid * (target_mm - home));
    if (leg_reachable(leg, p)) {
      lo = mid;
      edge = p;
    } else {
      hi = mid;
    }
  }
  const LegAngles best = edge ? leg_ik(leg, *edge, false).angles : home_angles_[index(leg)];
  ++report_.clamped_targets;
  report_.worst_clamp_mm = std::max(report_.worst_clamp_mm, (1.0 - lo) * (target_mm - home).norm());
  return best;
}

JointAngles WalkEngine::stance(const JointAngles& others) const {
  JointAngles out = others;
  for (Leg leg : kLegs) {
    IkResult r = leg_ik(leg, vec(locus_centre_mm(gait_, leg)));
    const JointAngles s = default_stance();
    const LegAngles a = r.ok() ? r.angles : LegAngles{s[leg_joint(leg, 0)], s[leg_joint(leg, 1)], s[leg_joint(leg, 2)]};
    out[leg_joint(leg, 0)] = a.rotator_deg;
    out[leg_joint(leg, 1)] = a.elevator_deg;
    out[leg_joint(leg, 2)] = a.knee_deg;
  }
  return out;
}

JointAngles WalkEngine::step(double dt, const JointAngles& others) {
  ++report_.frames;
  const double max_change = options_.command_rate_per_s * dt;
  current_.forward = approach(current_.forward, target_.forward, max_change);
  current_.turn = approach(current_.turn, target_.turn, max_change);
  current_.sideways = approach(current_.sideways, target_.sideways, max_change);
  const double lift_rate = dt / std::max(1e-6, options_.lift_ramp_cycles * gait_.locus_time);
  const bool settled = current_ == WalkCommand{} && lift_ == 0.0;
  if (stopping_ && settled) stopped_ = true;
  if (!stopped_) {
    lift_ = approach(lift_, stopping_ ? 0.0 : 1.0, lift_rate);
    phase_ += dt / gait_.locus_time;
    phase_ -= std::floor(phase_);
  }
  GaitParams g = gait_;
  g.front_locus_height *= lift_;
  g.rear_locus_height *= lift_;
  JointAngles out = others;
  for (Leg leg : kLegs) {
    const LegAngles a = solve(leg, foot_target_mm(g, current_, leg, phase_));
    out[leg_joint(leg, 0)] = a.rotator_deg;
    out[leg_joint(leg, 1)] = a.elevator_deg;
    out[leg_joint(leg, 2)] = a.knee_deg;
  }
  return out;
}

void WalkEngine::step(Robot& robot) {
  robot.set_targets_deg(step(RobotModel::kFrameSeconds, robot.servos().targets()));
}

}  // namespace laylearn
