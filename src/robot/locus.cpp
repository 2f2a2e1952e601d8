#include "robot/locus.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace laylearn {

double leg_phase_offset(Leg leg) { return (leg == Leg::LF || leg == Leg::RH) ? 0.0 : 0.5; }

namespace {
double leg_phase(Leg leg, double phase) {
  double p = phase + leg_phase_offset(leg);
  p -= std::floor(p);
  return p;
}
double clamp_fraction(double f) { return std::clamp(f, 0.05, 0.95); }
}  // namespace

Eigen::Vector3d locus_centre_mm(const GaitParams& g, Leg leg, const LocusGeometry& geo) {
  const bool front = is_front(leg);
  const double side = is_left(leg) ? 1.0 : -1.0;
  const double fore_aft_cm = front ? g.front_locus_y : g.rear_locus_y;
  const double outward_cm = front ? g.front_locus_x : g.rear_locus_x;
  const double body_height_cm = front ? g.front_body_height : g.rear_body_height;
  return {(front ? geo.j1_x_mm : -geo.j1_x_mm) + 10.0 * fore_aft_cm,
          side * (geo.foot_y_mm + 10.0 * outward_cm),
          -(10.0 * body_height_cm - geo.foot_radius_mm)};
}

Eigen::Vector2d stroke_mm(const GaitParams& g, const WalkCommand& cmd, Leg leg, const LocusGeometry& geo) {
  const double length_mm = 10.0 * std::max(0.0, g.locus_length);
  const double forward = std::clamp(cmd.forward, -1.0, 1.0);
  const double sideways = std::clamp(cmd.sideways, -1.0, 1.0);
  const double turn = std::clamp(cmd.turn, -1.0, 1.0);
  // Turning: every foot strokes along the tangent of the circle through its locus centre, so the
  // body rotates about its own centre; the skew multiplier is that stroke in locus lengths.
  const Eigen::Vector3d c = locus_centre_mm(g, leg, geo);
  Eigen::Vector2d radial(c.x(), c.y());
  const Eigen::Vector2d tangent = Eigen::Vector2d(-radial.y(), radial.x()).normalized();
  Eigen::Vector2d d = length_mm * (forward * Eigen::Vector2d::UnitX() + sideways * Eigen::Vector2d::UnitY() +
                                   turn * g.skew_multiplier * tangent);
  // A combined command never asks for a longer stroke than the locus length.
  if (d.norm() > length_mm && d.norm() > 0) d *= length_mm / d.norm();
  return d;
}

bool on_ground(const GaitParams& g, Leg leg, double phase) {
  return leg_phase(leg, phase) < clamp_fraction(g.ground_fraction);
}

Eigen::Vector3d foot_target_mm(const GaitParams& g, const WalkCommand& cmd, Leg leg, double phase,
                               const LocusGeometry& geo) {
  const Eigen::Vector3d c = locus_centre_mm(g, leg, geo);
  const Eigen::Vector2d d = stroke_mm(g, cmd, leg, geo);
  const double beta = clamp_fraction(g.ground_fraction);
  const double p = leg_phase(leg, phase);
  const double height_mm = 10.0 * std::max(0.0, is_front(leg) ? g.front_locus_height : g.rear_locus_height);
  Eigen::Vector3d out = c;
  if (p < beta) {
    // Stance: the foot is pushed back along the stroke at constant speed.
    const double u = p / beta;
    out.head<2>() += d * (0.5 - u);
  } else {
    // Swing: half an ellipse, from the back of the stroke to its front, lifted by the height.
    const double v = (p - beta) / (1.0 - beta);
    out.head<2>() += d * (-0.5 * std::cos(std::numbers::pi * v));
    out.z() += height_mm * std::sin(std::numbers::pi * v);
  }
  return out;
}

}  // namespace laylearn
