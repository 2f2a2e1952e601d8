// The ERS-7's 16 joints: names, order, Sony's software limits and servo speed limits, in degrees.
#pragma once

#include <array>
#include <cstddef>
#include <optional>
#include <string_view>

namespace laylearn {

inline constexpr std::size_t kNumJoints = 16;
inline constexpr std::size_t kNumLegs = 4;

// The order is the MJCF's and every JointAngles array's.
enum class JointId : int {
  LF_rotator,
  LF_elevator,
  LF_knee,
  RF_rotator,
  RF_elevator,
  RF_knee,
  LH_rotator,
  LH_elevator,
  LH_knee,
  RH_rotator,
  RH_elevator,
  RH_knee,
  neck_tilt,
  neck_pan,
  head_nod,
  mouth,
};

enum class Leg : int { LF, RF, LH, RH };
inline constexpr std::array<Leg, kNumLegs> kLegs{Leg::LF, Leg::RF, Leg::LH, Leg::RH};

struct JointInfo {
  std::string_view name;
  double lower_deg, upper_deg;
  double max_speed_deg_s;  // the servo layer never moves a target faster than this
};

// Sony's software limits in the Tekkotsu sign convention (docs/robot-model.md, "Limits").
const JointInfo& joint_info(JointId j);
std::string_view joint_name(JointId j);
std::optional<JointId> joint_by_name(std::string_view name);
constexpr std::size_t index(JointId j) { return static_cast<std::size_t>(j); }
constexpr JointId joint_at(std::size_t i) { return static_cast<JointId>(i); }

std::string_view leg_name(Leg leg);  // "LF", "RF", "LH", "RH"
constexpr std::size_t index(Leg leg) { return static_cast<std::size_t>(leg); }
constexpr bool is_front(Leg leg) { return leg == Leg::LF || leg == Leg::RF; }
constexpr bool is_left(Leg leg) { return leg == Leg::LF || leg == Leg::LH; }
// k = 0 rotator, 1 elevator, 2 knee
constexpr JointId leg_joint(Leg leg, int k) {
  return joint_at(3 * index(leg) + static_cast<std::size_t>(k));
}

// Angles of all 16 joints in degrees, indexed by JointId.
struct JointAngles {
  std::array<double, kNumJoints> deg{};
  double& operator[](JointId j) { return deg[index(j)]; }
  double operator[](JointId j) const { return deg[index(j)]; }
  bool operator==(const JointAngles&) const = default;
};

// All zero except the mouth, whose range excludes 0: it is closed (its upper limit).
JointAngles zero_pose();
bool within_limits(JointId j, double deg, double tolerance_deg = 1e-9);

}  // namespace laylearn
