#include "learn/gaussian_process.hpp"

#include <cmath>
#include <numbers>
#include <stdexcept>

namespace laylearn {

namespace {
// Jitter on the diagonal, in standardised units, so a (near) noise-free fit stays positive
// definite.
constexpr double kJitter = 1e-8;

double matern52(double r, double lengthscale) {
  const double s = std::sqrt(5.0) * r / lengthscale;
  return (1 + s + s * s / 3) * std::exp(-s);
}

Eigen::MatrixXd correlation(const Eigen::MatrixXd& x, double lengthscale) {
  const Eigen::Index n = x.rows();
  Eigen::MatrixXd k(n, n);
  for (Eigen::Index i = 0; i < n; ++i) {
    k(i, i) = 1;
    for (Eigen::Index j = 0; j < i; ++j) {
      k(i, j) = k(j, i) = matern52((x.row(i) - x.row(j)).norm(), lengthscale);
    }
  }
  return k;
}

Eigen::VectorXd standardise(const Eigen::VectorXd& y, double& mean, double& sd) {
  mean = y.mean();
  sd = GaussianProcess::target_sd(y);
  return (y.array() - mean) / sd;
}
}  // namespace

double GaussianProcess::target_sd(const Eigen::VectorXd& y) {
  if (y.size() < 2) return 1;
  const double sd =
      std::sqrt((y.array() - y.mean()).square().sum() / static_cast<double>(y.size()));
  return sd > 0 ? sd : 1;
}

GaussianProcess::GaussianProcess(Eigen::MatrixXd x, const Eigen::VectorXd& y, const GpHyper& hyper)
    : x_(std::move(x)), hyper_(hyper) {
  if (x_.rows() != y.size() || y.size() == 0) {
    throw std::invalid_argument("GaussianProcess: needs as many targets as points, at least one");
  }
  const Eigen::VectorXd ys = standardise(y, y_mean_, y_sd_);
  const Eigen::Index n = x_.rows();
  Eigen::MatrixXd k = hyper_.signal_var * correlation(x_, hyper_.lengthscale);
  k.diagonal().array() += hyper_.noise_var + kJitter;
  llt_.compute(k);
  if (llt_.info() != Eigen::Success)
    throw std::runtime_error("GaussianProcess: kernel not positive definite");
  alpha_ = llt_.solve(ys);
  const Eigen::MatrixXd l = llt_.matrixL();
  lml_ = -0.5 * ys.dot(alpha_) - l.diagonal().array().log().sum() -
         0.5 * static_cast<double>(n) * std::log(2 * std::numbers::pi);
}

GpHyper GaussianProcess::fit_hyper(const Eigen::MatrixXd& x, const Eigen::VectorXd& y,
                                   std::optional<double> fixed_noise_var) {
  double m = 0, sd = 1;
  const Eigen::VectorXd ys = standardise(y, m, sd);
  const double n = static_cast<double>(y.size());
  const double root_d = std::sqrt(static_cast<double>(x.cols()));
  const double lengths[] = {0.05, 0.1, 0.15, 0.25, 0.4, 0.6, 1.0, 2.0};
  const double ratios[] = {1e-4, 1e-3, 0.01, 0.05, 0.1, 0.3, 1.0, 3.0};
  const double signals[] = {0.1, 0.3, 0.6, 1.0, 2.0, 4.0, 10.0};
  GpHyper best;
  double best_lml = -HUGE_VAL;
  for (double l0 : lengths) {
    const double l = l0 * root_d;
    const Eigen::MatrixXd r = correlation(x, l);
    if (!fixed_noise_var) {
      for (double ratio : ratios) {
        Eigen::MatrixXd k = r;
        k.diagonal().array() += ratio + kJitter;
        Eigen::LLT<Eigen::MatrixXd> llt(k);
        if (llt.info() != Eigen::Success) continue;
        // With K = s2 (R + ratio I), the likelihood's maximum over s2 is at y'(R+ratio I)^-1 y / n.
        const double s2 = std::max(ys.dot(llt.solve(ys)) / n, 1e-12);
        const Eigen::MatrixXd lm = llt.matrixL();
        const double lml = -0.5 * n * std::log(s2) - lm.diagonal().array().log().sum();
        if (lml > best_lml) {
          best_lml = lml;
          best = {l, s2, ratio * s2};
        }
      }
    } else {
      for (double s2 : signals) {
        Eigen::MatrixXd k = s2 * r;
        k.diagonal().array() += *fixed_noise_var + kJitter;
        Eigen::LLT<Eigen::MatrixXd> llt(k);
        if (llt.info() != Eigen::Success) continue;
        const Eigen::MatrixXd lm = llt.matrixL();
        const double lml = -0.5 * ys.dot(llt.solve(ys)) - lm.diagonal().array().log().sum();
        if (lml > best_lml) {
          best_lml = lml;
          best = {l, s2, *fixed_noise_var};
        }
      }
    }
  }
  return best;
}

double GaussianProcess::kernel(const Eigen::VectorXd& a, const Eigen::VectorXd& b) const {
  return hyper_.signal_var * matern52((a - b).norm(), hyper_.lengthscale);
}

double GaussianProcess::mean(const Eigen::VectorXd& p) const {
  Eigen::VectorXd ks(x_.rows());
  for (Eigen::Index i = 0; i < x_.rows(); ++i) ks[i] = kernel(x_.row(i).transpose(), p);
  return y_mean_ + y_sd_ * ks.dot(alpha_);
}

void GaussianProcess::predict(const Eigen::VectorXd& p, double& mean, double& var) const {
  Eigen::VectorXd ks(x_.rows());
  for (Eigen::Index i = 0; i < x_.rows(); ++i) ks[i] = kernel(x_.row(i).transpose(), p);
  mean = y_mean_ + y_sd_ * ks.dot(alpha_);
  const Eigen::VectorXd v = llt_.matrixL().solve(ks);
  var = std::max(hyper_.signal_var - v.squaredNorm(), 0.0) * y_sd_ * y_sd_;
}

}  // namespace laylearn
