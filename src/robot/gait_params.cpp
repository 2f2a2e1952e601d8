#include "robot/gait_params.hpp"

#include <stdexcept>

namespace laylearn {

namespace {
// Pointers to the members, in the order of names(); keeps the name list and the struct in step.
constexpr std::array<double GaitParams::*, 12> kMembers = {
    &GaitParams::front_locus_height, &GaitParams::front_locus_x,     &GaitParams::front_locus_y,
    &GaitParams::rear_locus_height,  &GaitParams::rear_locus_x,      &GaitParams::rear_locus_y,
    &GaitParams::locus_length,       &GaitParams::skew_multiplier,   &GaitParams::front_body_height,
    &GaitParams::rear_body_height,   &GaitParams::locus_time,        &GaitParams::ground_fraction};
}  // namespace

const std::array<std::string, 12>& GaitParams::names() {
  static const std::array<std::string, 12> kNames = {
      "front_locus_height", "front_locus_x",     "front_locus_y",     "rear_locus_height",
      "rear_locus_x",       "rear_locus_y",      "locus_length",      "skew_multiplier",
      "front_body_height",  "rear_body_height",  "locus_time",        "ground_fraction"};
  return kNames;
}

GaitParams GaitParams::from_policy(const ParameterSpace& space, const Policy& policy) {
  GaitParams g;
  for (std::size_t i = 0; i < kMembers.size(); ++i) {
    auto idx = space.index_of(names()[i]);
    if (!idx) throw std::invalid_argument("the gait space has no parameter '" + names()[i] + "'");
    g.*kMembers[i] = policy[static_cast<Eigen::Index>(*idx)];
  }
  return g;
}

Policy GaitParams::to_policy(const ParameterSpace& space) const {
  Policy p = space.initial();
  for (std::size_t i = 0; i < kMembers.size(); ++i) {
    auto idx = space.index_of(names()[i]);
    if (!idx) throw std::invalid_argument("the gait space has no parameter '" + names()[i] + "'");
    p[static_cast<Eigen::Index>(*idx)] = this->*kMembers[i];
  }
  return p;
}

}  // namespace laylearn
