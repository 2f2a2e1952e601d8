// The five learned parameters of ball acquisition (Fidelman & Stone, Table II) and the decision
// they make each camera frame (Fig. 4), as a pure function of the percepts.
#pragma once

#include <array>
#include <string>

#include "core/parameter_space.hpp"
#include "robot/gait_params.hpp"

namespace laylearn {

struct AcquisitionParams {
  double slowdown_dist = 200;   // mm: ball distance at which slowing down begins
  double slowdown_factor = 0.8; // gait speed factor applied from there, in [0, 1]
  double capture_angle = 15;    // deg: largest ball angle at which the capture may begin
  double capture_dist = 110;    // mm: ball distance at which the capture begins
  double turn_cutoff = 90;      // deg: from this ball angle on, turn in place instead of walking

  static const std::array<std::string, 5>& names();
  static AcquisitionParams from_policy(const ParameterSpace& space, const Policy& policy);
};

// What the approach does this frame.
enum class ApproachAction {
  kSearch,         // ball not seen: turn in place and scan for it
  kTurnInPlace,    // |angle| >= turn_cutoff: turn toward the ball without walking
  kWalkFast,       // distance > slowdown_dist: walk at the gait's full speed toward the ball
  kWalkSlow,       // walk at full speed x slowdown_factor toward the ball
  kCapture,        // within capture_dist and capture_angle: lower the head now (O2)
};
const char* action_name(ApproachAction a);

// The paper's F2 inputs.
struct BallPerceptF2 {
  bool seen = false;
  double angle_deg = 0;     // BallAngle in [-180, 180], + to the left
  double distance_mm = 0;   // BallDistance
};

// Fig. 4's decision, one camera frame at a time. The only output that is the learned layer's O2
// is whether the action is kCapture; the rest is how the approach walks meanwhile. Fig. 4 is two
// loops in sequence, so once the slow phase has begun it lasts until the capture attempt, even
// if the ball is pushed back beyond slowdown_dist.
class ApproachDecider {
 public:
  explicit ApproachDecider(AcquisitionParams p) : p_(p) {}
  ApproachAction step(const BallPerceptF2& ball);
  bool slowed() const { return slowed_; }
  const AcquisitionParams& params() const { return p_; }

 private:
  AcquisitionParams p_;
  bool slowed_ = false;
};

// The walk command for an approach action: forward at 1 or slowdown_factor, turning toward
// the ball in proportion to its angle (saturating at `turn_gain_deg` degrees); turning in place
// and searching turn at full rate toward the ball's (last known) side.
WalkCommand approach_command(const AcquisitionParams& p, ApproachAction a, const BallPerceptF2& ball,
                             double turn_gain_deg = 30.0, double search_turn_sign = 1.0);

}  // namespace laylearn
