// A benchmark task for a stack of layers: a noisy quadratic whose optimum is moved by the policy a
// lower layer learned (docs/benchmark-tasks.md), so a two-layer benchmark stack is only solved by
// using what the lower layer handed over.
#pragma once

#include <filesystem>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "core/config_node.hpp"
#include "core/parameter_space.hpp"
#include "tasks/benchmark_tasks.hpp"

namespace laylearn {

// optimum_i = offset_i + (the lower policy's value of shift[i], when parameter i is shifted).
// A trial's value is the noisy quadratic's minus `penalty`: the sum over `prefer: {lower
// parameter: target}` of (lower value - target)^2, what this task loses to the lower policy
// however well its own parameters do (a lower layer's choice the upper task also cares about).
class ShiftedQuadratic final : public BenchmarkTask {
 public:
  ShiftedQuadratic(ParameterSpace space, Policy optimum, Eigen::VectorXd scale, double noise_sd,
                   BenchmarkTiming timing, double penalty = 0);
  std::string name() const override { return "shifted_quadratic"; }
  std::string score_unit() const override { return "negative squared scaled distance"; }
  TrialOutcome draw(const Policy& policy, Rng& rng) const override;
  const Policy& optimum() const { return inner_.optimum(); }
  double penalty() const { return penalty_; }

 private:
  NoisyQuadratic inner_;
  double penalty_ = 0;
};

std::unique_ptr<Task> make_shifted_quadratic(const ConfigNode& node, const ParameterSpace& space,
                                             const std::filesystem::path& config_dir);

}  // namespace laylearn
