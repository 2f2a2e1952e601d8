#include "tasks/ball_acquisition.hpp"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <initializer_list>
#include <sstream>
#include <utility>
#include <vector>

#include "core/errors.hpp"
#include "core/format.hpp"
#include "core/policy_file.hpp"
#include "robot/gait_file.hpp"
#include "tasks/acquisition_summary.hpp"
#include "tasks/acquisition_worker.hpp"

namespace laylearn {
std::string acquisition_space_path() {
  return (std::filesystem::path(configs_dir()) / "acquisition-space.yaml").string();
}
std::string initial_acquisition_path() {
  return (std::filesystem::path(configs_dir()) / "acquisition-initial.yaml").string();
}

const ParameterSpace& acquisition_space() {
  static const ParameterSpace space = [] {
    ParameterSpace s = ParameterSpace::from_config(ConfigNode::load_file(acquisition_space_path()));
    AcquisitionParams::from_policy(s, s.initial());  // it must hold the five parameters
    return s;
  }();
  return space;
}

BallAcquisition::BallAcquisition(ParameterSpace space, BallAcquisitionSettings settings)
    : space_(std::move(space)),
      settings_(std::move(settings)),
      model_(RobotModel::load(settings_.scene.empty() ? default_scene_path() : settings_.scene)),
      traces_(std::make_shared<AcquisitionTraceStore>()) {
  for (const std::string& n : AcquisitionParams::names()) {
    if (!space_.index_of(n)) {
      throw InputError("the ball_acquisition task needs a parameter space with '" + n +
                       "' (configs/acquisition-space.yaml has all five)");
    }
  }
  if (!model_->has_ball()) throw InputError("the scene " + model_->path() + " has no ball");
}

nlohmann::ordered_json BallAcquisition::summarise(std::span<const TrialOutcome> trials) const {
  nlohmann::ordered_json j = Task::summarise(trials);
  j["ball_acquisition"] = AcquisitionSummary::of(trials).to_json();
  return j;
}

std::unique_ptr<Worker> BallAcquisition::make_worker() const {
  return std::make_unique<AcquisitionWorker>(*this);
}

namespace {

// The setting `key` as one of the named choices ("a or b" expected otherwise); `fallback` when
// the key is absent.
template <class E>
E read_choice(const ConfigNode& node, const char* key, E fallback,
              std::initializer_list<std::pair<const char*, E>> choices) {
  const auto n = node.get(key);
  if (!n) return fallback;
  const std::string v = n->as_string();
  std::vector<std::string> names;
  for (const auto& [name, value] : choices) {
    if (v == name) return value;
    names.emplace_back(name);
  }
  n->fail(join(names, " or "));
}

}  // namespace

BallAcquisitionSettings read_ball_acquisition_settings(const ConfigNode& node,
                                                       const std::filesystem::path& config_dir) {
  node.check_keys(
      {"name", "gait", "mode", "reward", "time_limit_s", "near_wall_mm", "perception", "capture"});
  BallAcquisitionSettings s;
  // A gait file or the gait inline (the path-free form for robots on other machines).
  s.gait = gait_from_config(read_policy_setting(node.at("gait"), config_dir).policy);
  s.mode =
      read_choice(node, "mode", s.mode,
                  {{"continuous", AcquisitionMode::continuous}, {"reset", AcquisitionMode::reset}});
  s.reward = read_choice(
      node, "reward", s.reward,
      {{"sensor", AcquisitionReward::sensor}, {"under_chin", AcquisitionReward::under_chin}});
  s.time_limit_s = node.get_double("time_limit_s", s.time_limit_s);
  if (!(s.time_limit_s > 0 && s.time_limit_s <= 3600))
    node.at("time_limit_s").fail("a time in (0, 3600] s");
  s.near_wall_mm = node.get_double("near_wall_mm", s.near_wall_mm);
  if (!(s.near_wall_mm >= 0 && s.near_wall_mm <= 1500))
    node.at("near_wall_mm").fail("a distance in [0, 1500] mm");
  if (auto p = node.get("perception")) {
    const std::filesystem::path pp =
        p->as_existing_file(config_dir, "an existing perception config file");
    s.perception = load_perception_config(pp.string());
  }
  if (auto c = node.get("capture")) s.behaviour.capture = read_capture_settings(*c);
  return s;
}

CaptureSettings read_capture_settings(const ConfigNode& node) {
  node.expect_map();
  node.check_keys({"crouch", "front_foot_drop_mm", "hind_foot_drop_mm", "walk_on_s", "lower_s",
                   "head_delay_s", "tilt_command_deg", "nod_command_deg", "settle_s",
                   "captured_above_tilt_deg"});
  CaptureSettings c;
  const auto in = [&](const char* key, double& v, double lo, double hi, const char* what) {
    v = node.get_double(key, v);
    if (!(v >= lo && v <= hi))
      node.at(key).fail(std::string(what) + " in [" + fmt_num(lo) + ", " + fmt_num(hi) + "]",
                        fmt_num(v));
  };
  c.crouch = node.get_bool("crouch", c.crouch);
  in("front_foot_drop_mm", c.front_foot_drop_mm, 60, 130, "a foot drop below J1 (mm)");
  in("hind_foot_drop_mm", c.hind_foot_drop_mm, 60, 130, "a foot drop below J1 (mm)");
  in("walk_on_s", c.walk_on_s, 0, 2, "a time (s)");
  in("lower_s", c.lower_s, 0, 2, "a time (s)");
  in("head_delay_s", c.head_delay_s, 0, 2, "a time (s)");
  in("tilt_command_deg", c.tilt_command_deg, -75, 0, "a neck tilt (deg)");
  in("nod_command_deg", c.nod_command_deg, -15, 45, "a head nod (deg)");
  in("captured_above_tilt_deg", c.captured_above_tilt_deg, -75, 0, "a neck tilt (deg)");
  in("settle_s", c.settle_s, 0.01, 5, "a time (s)");
  if (c.settle_s < c.walk_on_s + c.lower_s) {
    node.at("settle_s").fail("a time no shorter than walk_on_s + lower_s (" +
                                 fmt_num(c.walk_on_s + c.lower_s) + " s)",
                             fmt_num(c.settle_s));
  }
  if (c.settle_s <= c.head_delay_s) {
    node.at("settle_s")
        .fail("a time longer than head_delay_s (" + fmt_num(c.head_delay_s) +
                  " s), so that the head is down when the tilt is read",
              fmt_num(c.settle_s));
  }
  return c;
}

std::unique_ptr<Task> make_ball_acquisition(const ConfigNode& node, const ParameterSpace& space,
                                            const std::filesystem::path& config_dir) {
  return std::make_unique<BallAcquisition>(space, read_ball_acquisition_settings(node, config_dir));
}

}  // namespace laylearn
