// `laylearn robot info | fk | stand`: the simulated ERS-7 from the command line.
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <iostream>
#include <iterator>
#include <memory>
#include <sstream>
#include <string>

#include "cli/commands.hpp"
#include "cli/shared_options.hpp"
#include "core/errors.hpp"
#include "core/excerpt.hpp"
#include "core/format.hpp"
#include "core/rng.hpp"
#include "robot/mujoco_fk.hpp"
#include "robot/robot.hpp"

namespace laylearn::cli {
namespace {

std::string all_joint_names() {
  std::vector<std::string> names;
  for (std::size_t i = 0; i < kNumJoints; ++i) names.emplace_back(joint_name(joint_at(i)));
  return join(names, ", ");
}

// {joint: degrees} -> angles; joints not named are 0 (the mouth, whose range excludes 0, too).
JointAngles parse_angles(const std::string& text, const std::string& source) {
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(text);
  } catch (const nlohmann::json::parse_error& e) {
    throw InputError(source, "", "a JSON object {joint: degrees}",
                     "malformed JSON (" + json_error_text(e.what()) + ")");
  }
  if (!j.is_object())
    throw InputError(source, "", "a JSON object {joint: degrees}",
                     std::string("a JSON ") + j.type_name());
  JointAngles a;
  for (const auto& [name, value] : j.items()) {
    const auto id = joint_by_name(name);
    if (!id)
      throw InputError(source, name, "one of the joints " + all_joint_names(), "an unknown joint");
    if (!value.is_number())
      throw InputError(source, name, "an angle in degrees",
                       std::string("a JSON ") + value.type_name());
    const double deg = value.get<double>();
    const JointInfo& info = joint_info(*id);
    if (!std::isfinite(deg) || !within_limits(*id, deg))
      throw InputError(
          source, name,
          "an angle in [" + fmt_num(info.lower_deg) + ", " + fmt_num(info.upper_deg) + "] deg",
          fmt_num(deg));
    a[*id] = deg;
  }
  return a;
}

nlohmann::json vec(const Vec3mm& v) {
  const auto r = [](double x) { return std::round(x * 1e4) / 1e4; };  // 0.1 um: stable output
  return nlohmann::json::array({r(v.x), r(v.y), r(v.z)});
}

void info(const std::string& scene, bool json) {
  const auto model = RobotModel::load(scene);
  nlohmann::json out;
  out["joints"] = nlohmann::json::array();
  for (std::size_t i = 0; i < kNumJoints; ++i) {
    const JointInfo& ji = joint_info(joint_at(i));
    out["joints"].push_back(
        {{"name", std::string(ji.name)}, {"lower_deg", ji.lower_deg}, {"upper_deg", ji.upper_deg}});
  }
  out["total_mass_kg"] = std::round(model->total_mass_kg() * 1e9) / 1e9;
  if (json) {
    std::cout << out.dump() << "\n";
    return;
  }
  std::cout << "ERS-7 model " << scene << "\ntotal mass " << fmt_num(out["total_mass_kg"])
            << " kg\n";
  for (std::size_t i = 0; i < kNumJoints; ++i) {
    const JointInfo& ji = joint_info(joint_at(i));
    std::cout << "  " << ji.name << std::string(14 - ji.name.size(), ' ') << fmt_num(ji.lower_deg)
              << " .. " << fmt_num(ji.upper_deg) << " deg, max "
              << fmt_num(std::round(ji.max_speed_deg_s)) << " deg/s\n";
  }
}

void fk(const std::string& scene, bool json) {
  const std::string text{std::istreambuf_iterator<char>(std::cin),
                         std::istreambuf_iterator<char>()};
  const JointAngles a = parse_angles(text, "<stdin>");
  MujocoFk kin(RobotModel::load(scene));
  const BodyFrameFk r = kin.compute(a);
  nlohmann::json out;
  for (Leg leg : kLegs) out["feet_mm"][std::string(leg_name(leg))] = vec(r.feet_mm[index(leg)]);
  out["camera_mm"] = vec(r.camera_mm);
  if (json) {
    std::cout << out.dump() << "\n";
    return;
  }
  for (Leg leg : kLegs)
    std::cout << leg_name(leg) << " foot " << vec(r.feet_mm[index(leg)]).dump() << " mm\n";
  std::cout << "camera " << vec(r.camera_mm).dump() << " mm (body frame)\n";
}

void stand(const std::string& scene, double seconds, std::uint64_t seed, bool json) {
  if (!std::isfinite(seconds) || seconds <= 0 || seconds > 3600)
    throw InputError("<command line>", "--seconds", "a duration in (0, 3600] s", fmt_num(seconds));
  Robot robot(RobotModel::load(scene));
  // The seed perturbs the stance (legs up to 2 deg each), the place and the heading.
  Rng rng(Seed(seed).child("robot stand"));
  JointAngles stance = default_stance();
  for (std::size_t i = 0; i < 3 * kNumLegs; ++i) stance.deg[i] += rng.uniform(-2, 2);
  // On the field the ball is parked in a corner, well away from the robot.
  robot.reset(rng.uniform(-200, 200), rng.uniform(-200, 200), rng.uniform(-180, 180), stance, 1500,
              1000);
  bool fell = false;
  double zmin = robot.torso_pose().z_mm, zmax = zmin;
  const auto frames = static_cast<long>(std::lround(seconds / RobotModel::kFrameSeconds));
  for (long f = 0; f < frames; ++f) {
    robot.step_frame();
    const double z = robot.torso_pose().z_mm;
    zmin = std::min(zmin, z);
    zmax = std::max(zmax, z);
    fell = fell || robot.fallen();
  }
  const nlohmann::json out{{"fell", fell},
                           {"torso_height_mm_min", std::round(zmin * 1e3) / 1e3},
                           {"torso_height_mm_max", std::round(zmax * 1e3) / 1e3},
                           {"warnings", robot.warnings()}};
  if (json) {
    std::cout << out.dump() << "\n";
    return;
  }
  std::cout << (fell ? "fell" : "stood") << " for " << fmt_num(seconds) << " s; torso height "
            << fmt_num(out["torso_height_mm_min"]) << " .. " << fmt_num(out["torso_height_mm_max"])
            << " mm; " << robot.warnings() << " MuJoCo warnings\n";
}

}  // namespace

void add_robot_commands(CLI::App& app) {
  auto* robot = app.add_subcommand("robot", "The simulated Sony Aibo ERS-7 (docs/robot-model.md)");
  robot->require_subcommand(1);
  auto scene = std::make_shared<std::string>(default_scene_path());
  auto json = std::make_shared<bool>(false);
  const auto common = [&](CLI::App* c) {
    c->add_option("--scene", *scene, "MJCF scene including models/ers7/ers7.xml")
        ->capture_default_str();
    c->add_flag("--json", *json, "Print JSON");
  };
  auto* i = robot->add_subcommand("info", "Joints, their limits (deg) and the total mass");
  common(i);
  i->callback([scene, json] { info(*scene, *json); });
  auto* f = robot->add_subcommand(
      "fk", "Feet and camera in the body frame (mm) for {joint: deg} on stdin");
  common(f);
  f->callback([scene, json] { fk(*scene, *json); });
  auto* s = robot->add_subcommand("stand", "Stand still for a while; report falls and height");
  common(s);
  auto seconds = std::make_shared<double>(10.0);
  auto seed = std::make_shared<std::uint64_t>(0);
  s->add_option("--seconds", *seconds, "Simulated seconds")->capture_default_str();
  add_seed_option(*s, *seed, "Seed of the small perturbation of the start")->capture_default_str();
  s->callback([scene, json, seconds, seed] { stand(*scene, *seconds, *seed, *json); });
}

}  // namespace laylearn::cli
