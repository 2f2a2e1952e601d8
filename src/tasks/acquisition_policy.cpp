#include "tasks/acquisition_policy.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace laylearn {

const std::array<std::string, 5>& AcquisitionParams::names() {
  static const std::array<std::string, 5> kNames = {"slowdown_dist", "slowdown_factor", "capture_angle",
                                                    "capture_dist", "turn_cutoff"};
  return kNames;
}

AcquisitionParams AcquisitionParams::from_policy(const ParameterSpace& space, const Policy& policy) {
  auto value = [&](const std::string& n) {
    auto idx = space.index_of(n);
    if (!idx) throw std::invalid_argument("the acquisition space has no parameter '" + n + "'");
    return policy[static_cast<Eigen::Index>(*idx)];
  };
  AcquisitionParams p;
  p.slowdown_dist = value("slowdown_dist");
  p.slowdown_factor = value("slowdown_factor");
  p.capture_angle = value("capture_angle");
  p.capture_dist = value("capture_dist");
  p.turn_cutoff = value("turn_cutoff");
  return p;
}

const char* action_name(ApproachAction a) {
  switch (a) {
    case ApproachAction::kSearch: return "search";
    case ApproachAction::kTurnInPlace: return "turn_in_place";
    case ApproachAction::kWalkFast: return "walk_fast";
    case ApproachAction::kWalkSlow: return "walk_slow";
    case ApproachAction::kCapture: return "capture";
  }
  return "?";
}

ApproachAction ApproachDecider::step(const BallPerceptF2& ball) {
  if (!ball.seen) return ApproachAction::kSearch;
  const double angle = std::abs(ball.angle_deg);
  // Fig. 4: the capture begins once the ball is near enough and within the capture angle.
  if (ball.distance_mm <= p_.capture_dist && angle <= p_.capture_angle) return ApproachAction::kCapture;
  if (ball.distance_mm <= p_.slowdown_dist) slowed_ = true;
  if (angle >= p_.turn_cutoff) return ApproachAction::kTurnInPlace;
  return slowed_ ? ApproachAction::kWalkSlow : ApproachAction::kWalkFast;
}

WalkCommand approach_command(const AcquisitionParams& p, ApproachAction a, const BallPerceptF2& ball,
                             double turn_gain_deg, double search_turn_sign) {
  const double toward = ball.angle_deg >= 0 ? 1.0 : -1.0;
  switch (a) {
    case ApproachAction::kSearch: return {0.0, search_turn_sign >= 0 ? 1.0 : -1.0, 0.0};
    case ApproachAction::kTurnInPlace: return {0.0, toward, 0.0};
    case ApproachAction::kCapture: return {0.0, 0.0, 0.0};
    case ApproachAction::kWalkFast:
    case ApproachAction::kWalkSlow: {
      const double speed = a == ApproachAction::kWalkFast ? 1.0 : std::clamp(p.slowdown_factor, 0.0, 1.0);
      const double turn = std::clamp(ball.angle_deg / turn_gain_deg, -1.0, 1.0);
      return {speed, turn, 0.0};
    }
  }
  return {};
}

}  // namespace laylearn
