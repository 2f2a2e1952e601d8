#include "robot/joints.hpp"

namespace laylearn {
namespace {

// Speeds: Sony's recommended maxima (facts section 6) in deg/s: J1 4.9 rad/s, J2 and knee
// 5.3 rad/s, tilt1 3.2, pan 10, nod 5.8. The mouth has no published figure: the nod's is used.
constexpr double kDegPerRad = 57.29577951308232;
constexpr double kJ1 = 4.9 * kDegPerRad, kJ2 = 5.3 * kDegPerRad, kKnee = 5.3 * kDegPerRad;

// Rotator ranges: Sony lists -115..130 for the left legs and -130..115 for the right legs, in a
// convention mirrored between the sides; both say every leg swings 130 deg forward and 115 deg
// back. In ours (+ = away from the body: forward for front legs, backward for hind legs) that is
// -115..130 for the front legs and -130..115 for the hind legs.
constexpr std::array<JointInfo, kNumJoints> kJoints{{
    {"LF_rotator", -115, 130, kJ1},
    {"LF_elevator", -10, 88, kJ2},
    {"LF_knee", -25, 122, kKnee},
    {"RF_rotator", -115, 130, kJ1},
    {"RF_elevator", -10, 88, kJ2},
    {"RF_knee", -25, 122, kKnee},
    {"LH_rotator", -130, 115, kJ1},
    {"LH_elevator", -10, 88, kJ2},
    {"LH_knee", -25, 122, kKnee},
    {"RH_rotator", -130, 115, kJ1},
    {"RH_elevator", -10, 88, kJ2},
    {"RH_knee", -25, 122, kKnee},
    {"neck_tilt", -75, 0, 3.2 * kDegPerRad},
    {"neck_pan", -88, 88, 10.0 * kDegPerRad},
    {"head_nod", -15, 45, 5.8 * kDegPerRad},
    {"mouth", -55, -3, 5.8 * kDegPerRad},
}};

constexpr std::array<std::string_view, kNumLegs> kLegNames{"LF", "RF", "LH", "RH"};

}  // namespace

const JointInfo& joint_info(JointId j) { return kJoints[index(j)]; }
std::string_view joint_name(JointId j) { return kJoints[index(j)].name; }

std::optional<JointId> joint_by_name(std::string_view name) {
  for (std::size_t i = 0; i < kNumJoints; ++i)
    if (kJoints[i].name == name) return joint_at(i);
  return std::nullopt;
}

std::string_view leg_name(Leg leg) { return kLegNames[index(leg)]; }

JointAngles zero_pose() {
  JointAngles a;
  a[JointId::mouth] = joint_info(JointId::mouth).upper_deg;
  return a;
}

bool within_limits(JointId j, double deg, double tolerance_deg) {
  const JointInfo& info = joint_info(j);
  return deg >= info.lower_deg - tolerance_deg && deg <= info.upper_deg + tolerance_deg;
}

}  // namespace laylearn
