#include "field/geometry.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace laylearn {
namespace {

double distance_to_segment(const WallSegment& s, double x, double y) {
  const double dx = s.b[0] - s.a[0], dy = s.b[1] - s.a[1];
  const double len2 = dx * dx + dy * dy;
  double t = ((x - s.a[0]) * dx + (y - s.a[1]) * dy) / len2;
  t = std::clamp(t, 0.0, 1.0);
  return std::hypot(x - (s.a[0] + t * dx), y - (s.a[1] + t * dy));
}

std::vector<WallSegment> make_segments() {
  using namespace field;
  const double X = kHalfLengthMm, Y = kHalfWidthMm, c = kCornerLegMm, g = kGoalHalfWidthMm;
  const double back = X + kGoalDepthMm;
  std::vector<WallSegment> s;
  for (const double sx : {1.0, -1.0}) {
    for (const double sy : {1.0, -1.0}) {
      s.push_back({{sx * (X - c), sy * Y}, {sx * X, sy * (Y - c)}});  // corner hypotenuse
      s.push_back({{sx * X, sy * (Y - c)}, {sx * X, sy * g}});        // end wall piece
      s.push_back({{sx * X, sy * g}, {sx * back, sy * g}});           // goal side wall
    }
    s.push_back({{sx * back, -g}, {sx * back, g}});  // goal back wall
  }
  for (const double sy : {1.0, -1.0}) s.push_back({{-(X - c), sy * Y}, {X - c, sy * Y}});  // side
  return s;
}

}  // namespace

const std::vector<WallSegment>& field_wall_segments() {
  static const std::vector<WallSegment> segments = make_segments();
  return segments;
}

double distance_to_nearest_wall_mm(double x_mm, double y_mm) {
  double best = std::numeric_limits<double>::infinity();
  for (const auto& s : field_wall_segments())
    best = std::min(best, distance_to_segment(s, x_mm, y_mm));
  return best;
}

bool inside_field(double x_mm, double y_mm) {
  using namespace field;
  const double ax = std::abs(x_mm), ay = std::abs(y_mm);
  if (ax <= kHalfLengthMm && ay <= kHalfWidthMm) {
    // The corner triangles cut off the region beyond the line x + y = X + Y - leg.
    return ax + ay <= kHalfLengthMm + kHalfWidthMm - kCornerLegMm;
  }
  return ax <= kHalfLengthMm + kGoalDepthMm && ay <= kGoalHalfWidthMm;
}

}  // namespace laylearn
