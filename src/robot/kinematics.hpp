// Analytic leg kinematics of the ERS-7 in the body frame (mm, deg): the Tekkotsu chain of facts
// section 6, the same geometry as models/ers7/ers7.xml (tests hold the two together).
#pragma once

#include <array>
#include <string>

#include "robot/joints.hpp"

namespace laylearn {

struct Vec3mm {
  double x = 0, y = 0, z = 0;
};

struct LegAngles {
  double rotator_deg = 0, elevator_deg = 0, knee_deg = 0;
};

// The fixed geometry of one leg in the body frame.
struct LegGeometry {
  Vec3mm j1;         // J1 and J2 axes meet here: (+-65, +-62.5, 0)
  Vec3mm knee;       // knee from J2 at zero: (+-9, +-4.7, -69.5)
  Vec3mm foot;       // foot-ball centre from the knee at zero (Tekkotsu DH)
  double fore_sign;  // +1 front, -1 hind: + rotator / + knee move the foot by fore_sign * x
  double side_sign;  // +1 left, -1 right: + elevator moves the foot by side_sign * y
};
const LegGeometry& leg_geometry(Leg leg);
inline constexpr double kFootRadiusMm = 13.0;

// Foot-ball centre in the body frame.
Vec3mm leg_fk(Leg leg, const LegAngles& a);

enum class IkStatus { ok, too_far, too_close, out_of_lateral_reach, joint_limits };

struct IkResult {
  IkStatus status = IkStatus::ok;
  LegAngles angles;     // meaningful only when ok()
  std::string message;  // why the target was refused (empty when ok)
  bool ok() const { return status == IkStatus::ok; }
};

// Foot-ball centre (body frame, mm) -> joint angles within Sony's limits. Of the (up to four)
// solutions it prefers the knee bent the normal way (+ knee beyond the straight leg), then the
// smaller elevator. Never NaN: an unreachable target is a result with a reason, unless
// `with_message` is false (the walk engine's search for the reachable edge reads only the
// status, many times a frame).
IkResult leg_ik(Leg leg, const Vec3mm& foot_mm, bool with_message = true);

// leg_ik(leg, foot_mm).ok(), decided by the same arithmetic but stopping at the first solution
// within the joint limits instead of ranking them all: the walk engine's bisection toward the
// reachable edge asks only this, many times a frame.
bool leg_reachable(Leg leg, const Vec3mm& foot_mm);

}  // namespace laylearn
