// Where each foot should be, at a given phase of the trot (Kohl & Stone's half-elliptical loci).
#pragma once

#include <Eigen/Core>

#include <array>

#include "robot/gait_params.hpp"
#include "robot/joints.hpp"

namespace laylearn {

// The ERS-7 numbers the loci are placed by (facts section 6, body frame, mm).
struct LocusGeometry {
  double j1_x_mm = 65.0;         // front J1 at +65, rear at -65
  double foot_y_mm = 67.2;       // foot-ball centre with the leg straight down: J2 62.5 + 4.7
  double foot_radius_mm = 13.0;  // foot ball diameter 26
};

// The trot's phase offsets: diagonal pairs in phase (LF with RH, RF with LH), the pairs half a
// cycle apart.
double leg_phase_offset(Leg leg);

// The stroke of a foot over one stance, in the body's x-y plane (mm): the body advances by this
// vector over the planted foot, so the foot moves by minus it relative to the body. Forward and
// sideways commands scale the locus length along x and y; the turn command adds a stroke along
// the tangent of the foot's circle about the body centre. See docs/gait.md.
Eigen::Vector2d stroke_mm(const GaitParams& g, const WalkCommand& cmd, Leg leg,
                          const LocusGeometry& geo = {});

// The centre of a foot's locus in the body frame (mm): its fore-aft and sideways offsets from
// the leg, and the height that puts the ground at the body height below the J1 axis.
Eigen::Vector3d locus_centre_mm(const GaitParams& g, Leg leg, const LocusGeometry& geo = {});

// The target of a foot-ball centre in the body frame (mm) at cycle phase `phase` in [0, 1)
// (the leg's own offset is added inside). On the ground for the first ground_fraction of the
// leg's cycle, moving from +stroke/2 to -stroke/2; then a half-ellipse of height
// locus_height back to +stroke/2.
Eigen::Vector3d foot_target_mm(const GaitParams& g, const WalkCommand& cmd, Leg leg, double phase,
                               const LocusGeometry& geo = {});

// Whether a leg is in its ground (stance) part of the cycle at `phase`.
bool on_ground(const GaitParams& g, Leg leg, double phase);

}  // namespace laylearn
