// The ball-acquisition behaviour of Fidelman & Stone's Fig. 4 on the simulated ERS-7: search for
// the ball, approach it on the gait with the head tracking it (the five parameters decide when to
// slow down, when to turn in place and when to lower the head), capture, sense, kick the ball
// toward the field centre's side when it was captured, and turn 180 degrees in place. Stepped
// once per 8 ms control frame; perception runs at the camera's 30 Hz and the decision is made
// on each new camera frame, from BallAngle and BallDistance alone.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "robot/ball_search.hpp"
#include "robot/ball_touch.hpp"
#include "robot/capture_motion.hpp"
#include "robot/ground_pose.hpp"
#include "robot/head_tracker.hpp"
#include "robot/kick_motion.hpp"
#include "robot/localisation.hpp"
#include "robot/percept_delay.hpp"
#include "robot/perception.hpp"
#include "robot/perception_config.hpp"
#include "robot/turn_motion.hpp"
#include "robot/walk_engine.hpp"
#include "tasks/acquisition_policy.hpp"

namespace laylearn {

class Robot;

enum class AcquisitionState {
  search,
  turn_in_place,
  walk_fast,
  walk_slow,
  capture,
  sense,
  kick,
  turn_180
};
const char* state_name(AcquisitionState s);

// The trace's event names: "slowdown", "capture_attempt", "success", "failure", "kick", "turn".
struct BehaviourFrame {
  bool camera_frame = false;  // a camera frame was processed this control frame
  std::vector<const char*> events;
  bool trial_over = false;  // the 180-degree turn has finished
};

struct BehaviourSettings {
  CaptureSettings capture;
  KickSettings kick;
  TurnSettings turn;
  SearchSettings search;
  double approach_turn_gain_deg = 30;  // approach_command: full turn from this ball angle on
  double turn_180_deg = 180;
};

class AcquisitionBehaviour {
 public:
  // The Rngs must outlive the behaviour (they may be re-seeded in place between trials).
  AcquisitionBehaviour(Robot& robot, const GaitParams& gait, const AcquisitionParams& params,
                       const PerceptionConfig& perception, const BehaviourSettings& settings,
                       Rng& perception_rng, Rng& localisation_rng, Rng& imu_rng);

  // A new trial of Fig. 4: back to "locate ball" with a fresh approach decision (the percept's
  // memory of the ball is kept: the robot has not forgotten where it last saw it).
  void begin_trial();
  // The robot was stood up again (after a fall): the senses restart with the robot's clock.
  void restart_senses();

  // One control frame: read a camera frame if one is due, decide, set the robot's targets. The
  // caller then steps the robot.
  BehaviourFrame step();

  AcquisitionState state() const { return state_; }
  // The percept the behaviour acts on now: the newest frame whose sensing latency has elapsed.
  const BallPercept& percept() const { return acting_; }
  // The box the ball detector measured in the image of this control frame's camera frame, when
  // it detected the ball in it (full-body traces draw it over the camera view).
  std::optional<ImageBlob> exposed_blob() const {
    if (!percept_.last().seen) return std::nullopt;
    return percept_.last_blob();
  }
  BallPolar true_ball() const;
  HeadAngles measured_head() const;
  bool attempted() const { return attempted_; }
  bool captured() const { return captured_; }
  const BallPercept& attempt_percept() const { return attempt_percept_; }
  BallPolar attempt_truth() const { return attempt_truth_; }
  double sensed_tilt_deg() const { return capture_.sensed_tilt_deg(); }
  // Where the ball truly was (from the neck base) when the tilt was read: ground truth the robot
  // does not have, to tell a ball wedged under the chin from one the head merely rests on. None
  // before the capture motion's sensing (no attempt yet, or a fall during it).
  const std::optional<BallPolar>& sensed_truth() const { return sensed_truth_; }
  // What the ball touched then (ground truth as well): a ball trapped under the chin is pressed
  // against the chest; one the head rests on further out touches the head only.
  const BallTouch& sensed_touch() const { return sensed_touch_; }

 private:
  void approach(BehaviourFrame& out, bool new_frame);
  void start_turn(BehaviourFrame& out);

  Robot& robot_;
  GaitParams gait_;
  AcquisitionParams params_;
  BehaviourSettings settings_;
  WalkEngine engine_;
  HeadTracker head_;
  BallPerception percept_;
  GroundPoseEstimator ground_;
  PerceptDelay delay_;
  BallPercept acting_{};
  Localisation localisation_;
  ApproachDecider decider_;
  CaptureMotion capture_;
  KickMotion kick_;
  TurnMotion turn_;
  BallSearch search_;
  AcquisitionState state_ = AcquisitionState::search;
  WalkCommand command_{};
  double last_seen_sign_ = 1;
  bool slowed_reported_ = false, attempted_ = false, captured_ = false;
  BallPercept attempt_percept_{};
  BallPolar attempt_truth_{};
  std::optional<BallPolar> sensed_truth_;
  BallTouch sensed_touch_{};
};

}  // namespace laylearn
