// The 12 parameters of Kohl & Stone's half-elliptical trot, and the command a walk takes.
#pragma once

#include <array>
#include <string>

#include "core/parameter_space.hpp"

namespace laylearn {

// In the paper's units: centimetres and seconds (facts section 5). Following Kohl & Stone's
// table, a locus's "x" offset is sideways (outward from the leg's J2 joint, + = away from the
// body) and its "y" offset is fore-aft (+ = forward); the body frame itself has x forward.
struct GaitParams {
  double front_locus_height = 0;  // peak lift of a front foot's half-ellipse (cm)
  double front_locus_x = 0;       // sideways offset of the front loci (cm, + outward)
  double front_locus_y = 0;       // fore-aft offset of the front loci from J1 (cm, + forward)
  double rear_locus_height = 0;
  double rear_locus_x = 0;
  double rear_locus_y = 0;
  double locus_length = 0;        // fore-aft length of every locus at full forward command (cm)
  double skew_multiplier = 0;     // turning: see docs/gait.md ("The skew multiplier")
  double front_body_height = 0;   // height of the front J1 axes above the ground (cm)
  double rear_body_height = 0;    // height of the rear J1 axes above the ground (cm)
  double locus_time = 0;          // time for a foot to go once round its locus (s)
  double ground_fraction = 0;     // fraction of locus_time each foot spends on the ground

  // The dimension names, in this order, as configs and gait files spell them.
  static const std::array<std::string, 12>& names();
  // Reads the 12 values by name from a policy of `space`; throws std::invalid_argument if the
  // space lacks one of them.
  static GaitParams from_policy(const ParameterSpace& space, const Policy& policy);
  Policy to_policy(const ParameterSpace& space) const;
};

// What a walk is told while it walks. Fractions of the gait's own capability, each in [-1, 1]:
// forward 1 = the full locus length forward; turn 1 = the full turning stroke to the left.
struct WalkCommand {
  double forward = 0;
  double turn = 0;
  double sideways = 0;  // + left
  bool operator==(const WalkCommand&) const = default;
};

}  // namespace laylearn
