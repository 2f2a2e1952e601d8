#include "tasks/ball_acquisition.hpp"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <sstream>
#include <utility>

#include "core/errors.hpp"
#include "core/policy_file.hpp"
#include "robot/gait_file.hpp"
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

void AcquisitionTraceStore::put(std::uint64_t seed, std::string lines) {
  const std::lock_guard<std::mutex> lock(mutex_);
  by_seed_[seed] = std::move(lines);
}

std::string AcquisitionTraceStore::take(std::uint64_t seed) {
  const std::lock_guard<std::mutex> lock(mutex_);
  auto it = by_seed_.find(seed);
  if (it == by_seed_.end()) return {};
  std::string s = std::move(it->second);
  by_seed_.erase(it);
  return s;
}

std::string AcquisitionTraceStore::take_numbered(std::uint64_t seed, int& next_trial) {
  std::istringstream lines(take(seed));
  std::string out;
  int last = -1;
  for (std::string line; std::getline(lines, line);) {
    if (line.empty()) continue;
    nlohmann::ordered_json frame = nlohmann::ordered_json::parse(line);
    const int trial = frame["trial"].get<int>();
    last = std::max(last, trial);
    frame["trial"] = next_trial + trial;
    out += frame.dump() + "\n";
  }
  next_trial += last + 1;
  return out;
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

std::unique_ptr<Worker> BallAcquisition::make_worker() const {
  return std::make_unique<AcquisitionWorker>(*this);
}

BallAcquisitionSettings read_ball_acquisition_settings(const ConfigNode& node,
                                                       const std::filesystem::path& config_dir) {
  node.check_keys({"name", "gait", "mode", "time_limit_s", "near_wall_mm", "perception"});
  BallAcquisitionSettings s;
  // A gait file or the gait inline (the path-free form for robots on other machines).
  s.gait = gait_from_config(read_policy_setting(node.at("gait"), config_dir).policy);
  if (auto m = node.get("mode")) {
    const std::string v = m->as_string();
    if (v == "continuous") {
      s.mode = AcquisitionMode::continuous;
    } else if (v == "reset") {
      s.mode = AcquisitionMode::reset;
    } else {
      m->fail("continuous or reset");
    }
  }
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
  return s;
}

std::unique_ptr<Task> make_ball_acquisition(const ConfigNode& node, const ParameterSpace& space,
                                            const std::filesystem::path& config_dir) {
  return std::make_unique<BallAcquisition>(space, read_ball_acquisition_settings(node, config_dir));
}

}  // namespace laylearn
