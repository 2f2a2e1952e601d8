#include "robot/kinematics.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>

#include "core/format.hpp"

namespace laylearn {
namespace {

constexpr double kRad = std::numbers::pi / 180.0;

// Knee to foot-ball centre (Tekkotsu DH): front 65.434 mm at -4.4088 deg, rear 67.647 mm at
// -11.537 deg from the downward vertical, the front foot behind and the hind foot ahead of the
// knee.
LegGeometry make(Leg leg) {
  const double fs = is_front(leg) ? 1.0 : -1.0;
  const double ss = is_left(leg) ? 1.0 : -1.0;
  const double len = is_front(leg) ? 65.434 : 67.647;
  const double ang = (is_front(leg) ? -4.4088 : -11.537) * kRad;
  return {{fs * 65.0, ss * 62.5, 0.0},
          {fs * 9.0, ss * 4.7, -69.5},
          {fs * len * std::sin(ang), 0.0, -len * std::cos(ang)},
          fs,
          ss};
}
const std::array<LegGeometry, kNumLegs> kGeometry{make(Leg::LF), make(Leg::RF), make(Leg::LH),
                                                  make(Leg::RH)};

// Rotation about the body y axis, acting on (x, z): x' = x c + z s, z' = -x s + z c. A rotator
// or knee angle q turns the leg by phi = -fore_sign * q about y.
void rot_y(double phi, double& x, double& z) {
  const double c = std::cos(phi), s = std::sin(phi);
  const double nx = x * c + z * s, nz = -x * s + z * c;
  x = nx;
  z = nz;
}
// Rotation about the body x axis, acting on (y, z); an elevator angle q turns by side_sign * q.
void rot_x(double psi, double& y, double& z) {
  const double c = std::cos(psi), s = std::sin(psi);
  const double ny = y * c - z * s, nz = y * s + z * c;
  y = ny;
  z = nz;
}

// Knee-to-foot chain below J2 for knee angle q (deg), in the frame turned by rotator+elevator.
Vec3mm below_j2(const LegGeometry& g, double knee_deg) {
  Vec3mm f = g.foot;
  rot_y(-g.fore_sign * knee_deg * kRad, f.x, f.z);
  return {g.knee.x + f.x, g.knee.y + f.y, g.knee.z + f.z};
}

double wrap_deg(double d) {
  // remainder() is exact and returns d itself on (-180, 180]: the IK's angles are nearly always
  // there already, and the walk engine's bisection asks for about half a million of them in an
  // acquisition trial.
  if (d > -180.0 && d <= 180.0) return d;
  d = std::remainder(d, 360.0);
  return d <= -180.0 ? d + 360.0 : d;
}

// Clamps an acos argument that is out of [-1, 1] only by rounding.
bool safe_acos(double c, double& out) {
  constexpr double kTol = 1e-9;
  if (c > 1.0 + kTol || c < -1.0 - kTol) return false;
  out = std::acos(std::clamp(c, -1.0, 1.0));
  return true;
}

// What the knee's solution needs of a leg's geometry alone, worked out once per leg: |J2 -> foot|^2
// = kk + ff + 2 (A cos phi + B sin phi) = kk + ff + 2 R cos(phi - delta).
struct KneeReach {
  double R, delta, kk, ff;
};
KneeReach knee_reach(const LegGeometry& g) {
  const Vec3mm& k = g.knee;
  const Vec3mm& f = g.foot;
  const double A = k.x * f.x + k.z * f.z, B = k.x * f.z - k.z * f.x;
  return {std::hypot(A, B), std::atan2(B, A), k.x * k.x + k.y * k.y + k.z * k.z,
          f.x * f.x + f.z * f.z};
}
const std::array<KneeReach, kNumLegs> kKneeReach{knee_reach(kGeometry[0]), knee_reach(kGeometry[1]),
                                                 knee_reach(kGeometry[2]),
                                                 knee_reach(kGeometry[3])};

}  // namespace

const LegGeometry& leg_geometry(Leg leg) { return kGeometry[index(leg)]; }

Vec3mm leg_fk(Leg leg, const LegAngles& a) {
  const LegGeometry& g = leg_geometry(leg);
  Vec3mm v = below_j2(g, a.knee_deg);
  rot_x(g.side_sign * a.elevator_deg * kRad, v.y, v.z);
  rot_y(-g.fore_sign * a.rotator_deg * kRad, v.x, v.z);
  return {g.j1.x + v.x, g.j1.y + v.y, g.j1.z + v.z};
}

namespace {

// leg_ik, or with `first_ok` the first solution within the limits found (status ok, angles not
// the preferred ones): leg_reachable. With `first_ok` a knee or elevator angle outside its limits
// ends its branch before the joints after it are solved, so only ok() is meaningful then: a
// refusal's status may say out_of_lateral_reach where leg_ik would say joint_limits.
IkResult solve_leg(Leg leg, const Vec3mm& foot_mm, bool with_message, bool first_ok) {
  const LegGeometry& g = leg_geometry(leg);
  // The message is written only for a target that is refused: the walk engine's bisection asks
  // for many unreachable points per frame and reads only the status.
  const auto where = [&] {
    return std::string(leg_name(leg)) + " foot target (" + fmt_num(foot_mm.x) + ", " +
           fmt_num(foot_mm.y) + ", " + fmt_num(foot_mm.z) + ") mm: ";
  };
  // The refusal with its reason, or with the status alone.
  const auto refuse = [&](IkStatus status, const auto& reason) {
    return with_message ? IkResult{status, {}, where() + reason()} : IkResult{status, {}, {}};
  };
  if (!std::isfinite(foot_mm.x) || !std::isfinite(foot_mm.y) || !std::isfinite(foot_mm.z))
    return refuse(IkStatus::too_far, [] { return std::string("not a finite position"); });
  const double qx = foot_mm.x - g.j1.x, qy = foot_mm.y - g.j1.y, qz = foot_mm.z - g.j1.z;
  const double dist2 = qx * qx + qy * qy + qz * qz;

  // Knee: |J2 -> foot| depends on the knee alone (KneeReach).
  const auto [R, delta, kk, ff] = kKneeReach[index(leg)];
  const double c = (dist2 - kk - ff) / (2 * R);
  double spread = 0;
  if (!safe_acos(c, spread)) {
    const double d = std::sqrt(dist2);
    if (c > 0) {
      return refuse(IkStatus::too_far, [&] {
        return fmt_num(d) + " mm from J2, the leg reaches at most " +
               fmt_num(std::sqrt(kk + ff + 2 * R)) + " mm";
      });
    }
    return refuse(IkStatus::too_close, [&] {
      return fmt_num(d) + " mm from J2, the leg cannot fold closer than " +
             fmt_num(std::sqrt(kk + ff - 2 * R)) + " mm";
    });
  }
  // phi = -fore_sign * knee; the straight leg is phi = delta; "normal" bend is knee above it.
  struct Candidate {
    LegAngles a;
    double rank;
  };
  std::array<Candidate, 4> ok{};  // at most two knee and two elevator solutions
  std::size_t n_ok = 0;
  bool lateral_failed = true;
  const double target_angle = std::atan2(qx, qz);  // in the x-z plane, the same for every solution
  for (double sign_k : {1.0, -1.0}) {
    const double phi = delta - g.fore_sign * sign_k * spread;
    const double knee = wrap_deg(-g.fore_sign * phi / kRad);
    const bool knee_ok = within_limits(leg_joint(leg, 2), knee, 1e-7);
    if (first_ok && !knee_ok) continue;
    const Vec3mm cvec = below_j2(g, knee);
    // Elevator: q_y = c_y cos psi - c_z sin psi = rho cos(psi + gamma).
    const double rho = std::hypot(cvec.y, cvec.z), gamma = std::atan2(cvec.z, cvec.y);
    double lat = 0;
    if (!safe_acos(qy / rho, lat)) continue;
    lateral_failed = false;
    for (double sign_e : {1.0, -1.0}) {
      const double psi = -gamma + sign_e * lat;
      const double elev = wrap_deg(g.side_sign * psi / kRad);
      const bool elev_ok = within_limits(leg_joint(leg, 1), elev, 1e-7);
      if (first_ok && !elev_ok) continue;
      double ux = cvec.x, uy = cvec.y, uz = cvec.z;
      rot_x(psi, uy, uz);
      // Rotator: the angle in the x-z plane between u and q, phi1 = -fore_sign * rotator.
      const double phi1 = target_angle - std::atan2(ux, uz);
      const double rot = wrap_deg(-g.fore_sign * phi1 / kRad);
      const LegAngles a{rot, elev, knee};
      if (knee_ok && elev_ok && within_limits(leg_joint(leg, 0), rot, 1e-7)) {
        if (first_ok) return {IkStatus::ok, a, ""};
        ok[n_ok++] = {a, (sign_k > 0 ? 0.0 : 1000.0) + std::abs(elev)};
      }
    }
  }
  if (lateral_failed) {
    return refuse(IkStatus::out_of_lateral_reach,
                  [] { return std::string("lies too far to the side for this knee angle"); });
  }
  if (n_ok == 0) {
    return refuse(IkStatus::joint_limits,
                  [] { return std::string("every solution breaks a joint limit"); });
  }
  const auto best =
      std::min_element(ok.begin(), ok.begin() + static_cast<std::ptrdiff_t>(n_ok),
                       [](const Candidate& a, const Candidate& b) { return a.rank < b.rank; });
  return {IkStatus::ok, best->a, ""};
}

}  // namespace

IkResult leg_ik(Leg leg, const Vec3mm& foot_mm, bool with_message) {
  return solve_leg(leg, foot_mm, with_message, false);
}

bool leg_reachable(Leg leg, const Vec3mm& foot_mm) {
  return solve_leg(leg, foot_mm, false, true).ok();
}

}  // namespace laylearn
