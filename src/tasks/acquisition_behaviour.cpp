#include "tasks/acquisition_behaviour.hpp"

#include <cmath>

#include "robot/robot.hpp"

namespace laylearn {

const char* state_name(AcquisitionState s) {
  switch (s) {
    case AcquisitionState::search:
      return "search";
    case AcquisitionState::turn_in_place:
      return "turn_in_place";
    case AcquisitionState::walk_fast:
      return "walk_fast";
    case AcquisitionState::walk_slow:
      return "walk_slow";
    case AcquisitionState::capture:
      return "capture";
    case AcquisitionState::sense:
      return "sense";
    case AcquisitionState::kick:
      return "kick";
    case AcquisitionState::turn_180:
      return "turn_180";
  }
  return "?";
}

AcquisitionBehaviour::AcquisitionBehaviour(Robot& robot, const GaitParams& gait,
                                           const AcquisitionParams& params,
                                           const PerceptionConfig& perception,
                                           const BehaviourSettings& settings, Rng& perception_rng,
                                           Rng& localisation_rng, Rng& imu_rng)
    : robot_(robot),
      gait_(gait),
      params_(params),
      settings_(settings),
      engine_(gait),
      head_(perception.head_tracker),
      percept_(robot, perception.camera, perception.ball, perception_rng),
      ground_(perception.imu, imu_rng),
      delay_(perception.camera.latency_ms / 1000.0),
      localisation_(robot, perception.localisation, localisation_rng),
      decider_(params),
      capture_(gait, settings.capture),
      kick_(settings.kick),
      turn_(gait, settings.turn_180_deg, 1.0, settings.turn),
      search_(settings.search) {}

void AcquisitionBehaviour::begin_trial() {
  decider_ = ApproachDecider(params_);
  state_ = AcquisitionState::search;
  slowed_reported_ = attempted_ = captured_ = false;
  attempt_percept_ = {};
  attempt_truth_ = {};
  sensed_truth_.reset();
  sensed_touch_ = {};
  search_.start(last_seen_sign_);
}

void AcquisitionBehaviour::restart_senses() {
  percept_.reset();
  ground_.reset();
  delay_.clear();
  acting_ = {};
  head_.reset();
  engine_ = WalkEngine(gait_);
}

BallPolar AcquisitionBehaviour::true_ball() const { return percept_.true_ball(robot_); }

HeadAngles AcquisitionBehaviour::measured_head() const {
  return {robot_.joint_position_deg(JointId::neck_tilt),
          robot_.joint_position_deg(JointId::neck_pan),
          robot_.joint_position_deg(JointId::head_nod)};
}

void AcquisitionBehaviour::approach(BehaviourFrame& out, bool new_frame) {
  const BallPercept& p = acting_;
  if (new_frame) {
    const BallPerceptF2 f2{p.valid, p.ball.angle_deg, p.ball.distance_mm};
    if (p.valid && std::abs(p.ball.angle_deg) > 1.0)
      last_seen_sign_ = p.ball.angle_deg > 0 ? 1 : -1;
    const ApproachAction a = decider_.step(f2);
    if (decider_.slowed() && !slowed_reported_) {
      slowed_reported_ = true;
      out.events.push_back("slowdown");
    }
    if (a == ApproachAction::kCapture) {
      // O2: lower the head now. The walk is abandoned where it is; the motion takes the legs.
      attempted_ = true;
      attempt_percept_ = p;
      attempt_truth_ = true_ball();
      out.events.push_back("capture_attempt");
      capture_.start(robot_, &engine_);
      state_ = AcquisitionState::capture;
      capture_.step(robot_);
      return;
    }
    if (a == ApproachAction::kSearch) {
      if (state_ != AcquisitionState::search) search_.start(last_seen_sign_);
      state_ = AcquisitionState::search;
    } else {
      state_ = a == ApproachAction::kTurnInPlace ? AcquisitionState::turn_in_place
               : a == ApproachAction::kWalkFast  ? AcquisitionState::walk_fast
                                                 : AcquisitionState::walk_slow;
      command_ = approach_command(params_, a, f2, settings_.approach_turn_gain_deg);
    }
  }
  if (state_ == AcquisitionState::search) {
    search_.step(robot_, engine_, head_, p, measured_head());
  } else {
    const HeadAngles h = head_.update(p, measured_head(), RobotModel::kFrameSeconds);
    robot_.set_targets_deg({{JointId::neck_tilt, h.tilt_deg},
                            {JointId::neck_pan, h.pan_deg},
                            {JointId::head_nod, h.nod_deg}});
    engine_.command(command_);
  }
  engine_.step(robot_);
}

void AcquisitionBehaviour::start_turn(BehaviourFrame& out) {
  // Fig. 4 line 19. The head comes up to look ahead; the turn goes toward the field centre's
  // side (either way ends at the same heading; this way the ball, if still close, is swept
  // toward the open field).
  robot_.set_targets_deg({{JointId::neck_tilt, settings_.kick.recover_tilt_deg},
                          {JointId::neck_pan, 0.0},
                          {JointId::head_nod, 0.0}});
  const Side side = field_centre_side(localisation_.estimate(robot_));
  turn_ =
      TurnMotion(gait_, settings_.turn_180_deg, side == Side::left ? 1.0 : -1.0, settings_.turn);
  turn_.start(robot_);
  out.events.push_back("turn");
  state_ = AcquisitionState::turn_180;
}

BehaviourFrame AcquisitionBehaviour::step() {
  BehaviourFrame out;
  bool new_frame = false;
  ground_.update(robot_);  // the accelerometer and the joints, read every frame
  if (percept_.due(robot_.time_s())) {
    BallPercept exposed = percept_.observe(robot_, &ground_.pose());
    const HeadAngles h = measured_head();
    exposed.exposure_head_known = true;
    exposed.exposure_tilt_deg = h.tilt_deg;
    exposed.exposure_pan_deg = h.pan_deg;
    exposed.exposure_nod_deg = h.nod_deg;
    delay_.push(exposed);
    out.camera_frame = true;
  }
  if (auto ready = delay_.ready(robot_.time_s())) {
    acting_ = *ready;
    new_frame = true;
  }
  switch (state_) {
    case AcquisitionState::search:
    case AcquisitionState::turn_in_place:
    case AcquisitionState::walk_fast:
    case AcquisitionState::walk_slow:
      approach(out, new_frame);
      break;
    case AcquisitionState::capture:
    case AcquisitionState::sense:
      if (capture_.step(robot_)) {
        captured_ = capture_.captured();
        sensed_truth_ = true_ball();
        sensed_touch_ = robot_.ball_touch();
        out.events.push_back(captured_ ? "success" : "failure");
        if (captured_) {
          // Fig. 4 lines 13-16: kick toward the side the field centre lies on (away from the wall).
          kick_.start(robot_, field_centre_side(localisation_.estimate(robot_)));
          out.events.push_back("kick");
          state_ = AcquisitionState::kick;
        } else {
          start_turn(out);
        }
      } else if (capture_.sensing()) {
        state_ = AcquisitionState::sense;
      }
      break;
    case AcquisitionState::kick:
      if (kick_.step(robot_)) start_turn(out);
      break;
    case AcquisitionState::turn_180:
      if (turn_.step(robot_)) {
        out.trial_over = true;
        engine_ = WalkEngine(gait_);  // the next approach starts its walk from a stand
      }
      break;
  }
  return out;
}

}  // namespace laylearn
