// Gaussian-process regression with an isotropic Matern 5/2 kernel and a noise term, for
// Bayesian optimisation on inputs scaled to the unit cube.
#pragma once

#include <Eigen/Cholesky>
#include <Eigen/Core>

#include <optional>

namespace laylearn {

// Hyperparameters, for targets standardised to mean 0 and sd 1.
struct GpHyper {
  double lengthscale = 0.3;
  double signal_var = 1.0;
  double noise_var = 0.1;
};

class GaussianProcess {
 public:
  // x: one point per row. y is standardised internally (an sd of 0 counts as 1).
  GaussianProcess(Eigen::MatrixXd x, const Eigen::VectorXd& y, const GpHyper& hyper);

  // The hyperparameters maximising the marginal likelihood over a fixed grid: 8 lengthscales
  // (scaled by sqrt(dimensions)) times 8 noise-to-signal ratios, with the signal variance
  // profiled out in closed form; or, with the noise variance fixed (standardised units),
  // 8 lengthscales times 7 signal variances.
  static GpHyper fit_hyper(const Eigen::MatrixXd& x, const Eigen::VectorXd& y,
                           std::optional<double> fixed_noise_var);
  // sd of the targets as standardised (for turning a noise sd in score units into noise_var).
  static double target_sd(const Eigen::VectorXd& y);

  // Posterior of the latent function (noise excluded), in the units of y.
  double mean(const Eigen::VectorXd& p) const;
  void predict(const Eigen::VectorXd& p, double& mean, double& var) const;
  double log_marginal_likelihood() const { return lml_; }

  double kernel(const Eigen::VectorXd& a, const Eigen::VectorXd& b) const;

 private:
  Eigen::MatrixXd x_;
  GpHyper hyper_;
  double y_mean_ = 0, y_sd_ = 1;
  Eigen::LLT<Eigen::MatrixXd> llt_;
  Eigen::VectorXd alpha_;
  double lml_ = 0;
};

}  // namespace laylearn
