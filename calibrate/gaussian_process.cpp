// Gaussian-process regression and its hyperparameter search, on Eigen's Cholesky and NLopt's
// L-BFGS with the likelihood's exact gradient.
#include "calibrate/gaussian_process.hpp"

#include <nlopt.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <random>
#include <stdexcept>

#include "core/input_error.hpp"

namespace vibcon::calibrate {

namespace {

void check_shapes(const GpTrainingData& d) {
  const auto n = d.inputs.rows();
  if (n < 1) throw InputError("Gaussian process: no training point");
  if (d.targets.size() != n || d.noise_sd.size() != n)
    throw InputError("Gaussian process: inputs, targets and noise differ in length");
  if (!d.inputs.allFinite() || !d.targets.allFinite() || !d.noise_sd.allFinite() || (d.noise_sd.array() < 0).any())
    throw InputError("Gaussian process: a training value is not finite, or a noise is negative");
}

Eigen::MatrixXd covariance(const GpTrainingData& d, const GpHyperparameters& h) {
  const auto n = d.inputs.rows();
  Eigen::MatrixXd k(n, n);
  for (Eigen::Index i = 0; i < n; ++i)
    for (Eigen::Index j = 0; j <= i; ++j)
      k(i, j) = k(j, i) = gp_kernel(h, d.inputs.row(i).transpose(), d.inputs.row(j).transpose());
  k.diagonal().array() += d.noise_sd.array().square() + h.nugget_sd * h.nugget_sd;
  return k;
}

// The search runs over logarithms: length scales, signal and nugget are all scale parameters.
GpHyperparameters from_logs(const std::vector<double>& u, size_t dims) {
  GpHyperparameters h;
  for (size_t k = 0; k < dims; ++k) h.length_scales.push_back(std::exp(u[k]));
  h.signal_sd = std::exp(u[dims]);
  h.nugget_sd = std::exp(u[dims + 1]);
  return h;
}

}  // namespace

double gp_kernel(const GpHyperparameters& h, const Eigen::VectorXd& a, const Eigen::VectorXd& b) {
  double r2 = 0.0;
  for (Eigen::Index k = 0; k < a.size(); ++k) {
    const double z = (a[k] - b[k]) / h.length_scales[static_cast<size_t>(k)];
    r2 += z * z;
  }
  return h.signal_sd * h.signal_sd * std::exp(-0.5 * r2);
}

namespace {

struct Likelihood {
  double value;                   // log p; -infinity when the covariance is not positive definite
  std::vector<double> gradient;   // d log p / d log(parameter), when asked for
};

// One factorisation serves the value and the gradient: the search asks for both at each point.
Likelihood likelihood(const GpTrainingData& d, const GpHyperparameters& h, bool with_gradient) {
  check_shapes(d);
  const Eigen::MatrixXd k = covariance(d, h);
  const Eigen::LLT<Eigen::MatrixXd> llt(k);
  if (llt.info() != Eigen::Success) return {-std::numeric_limits<double>::infinity(), {}};
  const Eigen::VectorXd alpha = llt.solve(d.targets);
  const double log_det = 2.0 * llt.matrixLLT().diagonal().array().log().sum();
  const double n = static_cast<double>(d.targets.size());
  Likelihood out{-0.5 * d.targets.dot(alpha) - 0.5 * log_det - 0.5 * n * std::log(2.0 * std::numbers::pi), {}};
  if (!with_gradient) return out;
  // d log p / du = tr((alpha alpha^T - K^-1) dK/du) / 2 for each log hyperparameter u.
  const auto m = d.inputs.rows();
  const Eigen::MatrixXd w = alpha * alpha.transpose() - llt.solve(Eigen::MatrixXd::Identity(m, m));
  Eigen::MatrixXd signal = k;  // the kernel's part of K, without the noise on its diagonal
  signal.diagonal().array() -= d.noise_sd.array().square() + h.nugget_sd * h.nugget_sd;
  const size_t dims = h.length_scales.size();
  std::vector<double>& g = out.gradient;
  g.assign(dims + 2, 0.0);
  for (size_t q = 0; q < dims; ++q) {
    const auto col = static_cast<Eigen::Index>(q);
    double trace = 0.0;
    for (Eigen::Index i = 0; i < m; ++i)
      for (Eigen::Index j = 0; j < m; ++j) {
        const double z = (d.inputs(i, col) - d.inputs(j, col)) / h.length_scales[q];
        trace += w(i, j) * signal(i, j) * z * z;  // dK/dlog(length) = K_signal z^2
      }
    g[q] = 0.5 * trace;
  }
  g[dims] = 0.5 * 2.0 * (w.array() * signal.array()).sum();           // dK/dlog(signal) = 2 K_signal
  g[dims + 1] = 0.5 * 2.0 * h.nugget_sd * h.nugget_sd * w.trace();   // dK/dlog(nugget) = 2 nugget^2 I
  return out;
}

}  // namespace

double gp_log_marginal_likelihood(const GpTrainingData& d, const GpHyperparameters& h) {
  return likelihood(d, h, false).value;
}

std::vector<double> gp_log_likelihood_gradient(const GpTrainingData& d, const GpHyperparameters& h) {
  Likelihood l = likelihood(d, h, true);
  if (!std::isfinite(l.value)) throw InputError("Gaussian process: the covariance is not positive definite");
  return std::move(l.gradient);
}

GaussianProcess::GaussianProcess(GpTrainingData data, GpHyperparameters h) : data_(std::move(data)), h_(std::move(h)) {
  check_shapes(data_);
  if (h_.length_scales.size() != static_cast<size_t>(data_.inputs.cols()))
    throw InputError("Gaussian process: one length scale per input column is needed");
  llt_.compute(covariance(data_, h_));
  if (llt_.info() != Eigen::Success) throw InputError("Gaussian process: the covariance is not positive definite");
  alpha_ = llt_.solve(data_.targets);
}

Eigen::VectorXd GaussianProcess::covariances(const Eigen::VectorXd& x) const {
  Eigen::VectorXd k(data_.inputs.rows());
  for (Eigen::Index i = 0; i < k.size(); ++i) k[i] = gp_kernel(h_, x, data_.inputs.row(i).transpose());
  return k;
}

double GaussianProcess::mean(const Eigen::VectorXd& x) const { return covariances(x).dot(alpha_); }

double GaussianProcess::standard_deviation(const Eigen::VectorXd& x) const {
  const Eigen::VectorXd k = covariances(x);
  const double variance = gp_kernel(h_, x, x) - k.dot(llt_.solve(k));
  return std::sqrt(std::max(variance, 0.0));  // rounding can take a zero variance below 0
}

GpHyperparameters fit_gp_hyperparameters(const GpTrainingData& data, const GpFitSettings& s) {
  check_shapes(data);
  if (s.starts < 1 || s.starts > 100) throw_bad_field("starts", s.starts, "must be in [1, 100]");
  if (s.evaluations_per_start < 10) throw_bad_field("evaluations_per_start", s.evaluations_per_start, "must be >= 10");
  const size_t dims = static_cast<size_t>(data.inputs.cols());
  std::vector<double> lower(dims, std::log(GpBounds::min_length)), upper(dims, std::log(GpBounds::max_length));
  lower.push_back(std::log(GpBounds::min_signal));
  upper.push_back(std::log(GpBounds::max_signal));
  lower.push_back(std::log(GpBounds::min_nugget));
  upper.push_back(std::log(GpBounds::max_nugget));

  auto objective = [](unsigned count, const double* u, double* gradient, void* context) {
    const auto* c = static_cast<std::pair<const GpTrainingData*, size_t>*>(context);
    const Likelihood l = likelihood(*c->first, from_logs(std::vector<double>(u, u + count), c->second), gradient != nullptr);
    if (!std::isfinite(l.value)) {
      if (gradient) std::fill(gradient, gradient + count, 0.0);
      return 1e300;
    }
    if (gradient)
      for (unsigned k = 0; k < count; ++k) gradient[k] = -l.gradient[k];
    return -l.value;
  };
  std::pair<const GpTrainingData*, size_t> context{&data, dims};
  std::mt19937_64 random(s.seed);
  std::vector<double> best_u;
  double best = std::numeric_limits<double>::infinity();
  for (int start = 0; start < s.starts; ++start) {
    std::vector<double> u(dims + 2);
    for (size_t k = 0; k < u.size(); ++k) {
      // Uniform draws by hand: std::uniform_real_distribution is not the same on every library.
      // The first start draws too, and discards them, so that every later start keeps its draws.
      const double unit = static_cast<double>(random() >> 11) * 0x1.0p-53;
      u[k] = lower[k] + unit * (upper[k] - lower[k]);
    }
    if (start == 0) {
      std::fill(u.begin(), u.begin() + static_cast<std::ptrdiff_t>(dims), 0.0);  // unit length scales: the inputs' span
      u[dims] = 0.0;                                                              // unit signal: the targets' spread
      u[dims + 1] = std::log(0.1);
    }
    nlopt::opt opt(nlopt::LD_LBFGS, static_cast<unsigned>(u.size()));
    opt.set_lower_bounds(lower);
    opt.set_upper_bounds(upper);
    opt.set_min_objective(objective, &context);
    opt.set_xtol_rel(1e-6);
    opt.set_maxeval(s.evaluations_per_start);
    double value = 0.0;
    try {
      opt.optimize(u, value);
    } catch (const std::runtime_error&) {
      // NLopt ends a start on round-off or a failed line search; the point it reached counts.
      value = objective(static_cast<unsigned>(u.size()), u.data(), nullptr, &context);
    }
    if (value < best) {
      best = value;
      best_u = u;
    }
  }
  if (!std::isfinite(best) || best >= 1e300) throw InputError("Gaussian process: no hyperparameters give a positive definite covariance");
  return from_logs(best_u, dims);
}

}  // namespace vibcon::calibrate
