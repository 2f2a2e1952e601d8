#include "one_plus_one.hpp"

#include <cmath>
#include <memory>
#include <stdexcept>
#include <vector>

#include "core/config_node.hpp"
#include "core/rng.hpp"
#include "learn/learner_state.hpp"     // the helpers the shipped learners save their state with
#include "learn/registry.hpp"
#include "learn/stateful_learner.hpp"  // state() and restore() around the learner's own fields

namespace example {
namespace {

using laylearn::Candidate;
using laylearn::Evaluated;
using laylearn::ParameterSpace;
using laylearn::Policy;

class OnePlusOne final : public laylearn::StatefulLearner<OnePlusOne> {
 public:
  // `step`: the first mutation's standard deviation, in each parameter's increments.
  OnePlusOne(const ParameterSpace& space, double step, laylearn::Seed seed)
      : space_(space), step0_(step), step_(step), rng_(seed), parent_(space.initial()) {}

  std::string name() const override { return "one_plus_one"; }

  std::vector<Candidate> ask() override {
    const Eigen::VectorXd inc = space_.increments();
    child_ = parent_;
    for (Eigen::Index i = 0; i < child_.size(); ++i) child_[i] += step_ * inc[i] * rng_.normal();
    child_ = space_.clamp(child_);
    return {laylearn::make_candidate(parent_, "parent"), laylearn::make_candidate(child_, "child")};
  }

  void tell(std::span<const Evaluated> batch) override {
    const std::vector<double> s = laylearn::told_scores(batch, 2, name());
    const bool success = s[1] > s[0];
    if (success) parent_ = child_;
    step_ *= success ? 1.5 : std::pow(1.5, -0.25);  // the 1/5 rule
  }

  Policy recommend() const override { return parent_; }
  nlohmann::json settings() const override { return {{"step", step0_}}; }

 private:
  // StatefulLearner's state() writes the header (learner, settings, space) and these fields;
  // its restore() checks the header, calls restore_fields, and undoes it if that throws.
  friend class laylearn::StatefulLearner<OnePlusOne>;
  const ParameterSpace& state_space() const { return space_; }
  nlohmann::json state_fields() const {
    return {{"rng", rng_.save()},
            {"step", step_},
            {"parent", laylearn::vector_to_json(parent_)},
            {"child", laylearn::vector_to_json(child_.size() ? child_ : parent_)}};
  }
  void restore_fields(const nlohmann::json& s) {
    const auto n = static_cast<Eigen::Index>(space_.size());
    laylearn::Rng rng = laylearn::rng_from_state(s);
    const auto step = laylearn::state_field<double>(s, "step");
    Policy parent = laylearn::vector_from_json(laylearn::state_at(s, "parent"), n, "parent");
    Policy child = laylearn::vector_from_json(laylearn::state_at(s, "child"), n, "child");
    if (!(step > 0)) throw std::invalid_argument("one_plus_one state: step must be > 0");
    rng_ = rng;
    step_ = step;
    parent_ = parent;
    child_ = child;
  }

  ParameterSpace space_;
  double step0_, step_;
  laylearn::Rng rng_;
  Policy parent_, child_;
};

std::unique_ptr<laylearn::Learner> make_one_plus_one(const laylearn::ConfigNode& node,
                                                     const ParameterSpace& space,
                                                     laylearn::Seed seed) {
  node.check_keys({"name", "step"});
  const double step = node.get_double("step", 2);
  if (!(step > 0 && step <= 1000)) node.at("step").fail("a number in (0, 1000]");
  return std::make_unique<OnePlusOne>(space, step, seed);
}

}  // namespace

void register_one_plus_one() { laylearn::register_learner("one_plus_one", &make_one_plus_one); }

}  // namespace example
