// Gaussian-process regression: an anisotropic squared-exponential kernel (one length scale per
// input), each training point's own known noise plus a fitted nugget; the posterior mean and
// standard deviation at new inputs, the log marginal likelihood, and the hyperparameters that
// maximise it (NLopt L-BFGS on the exact gradient, from seeded random starts). Inputs should be scaled to about
// [0, 1] and targets to about unit spread: the hyperparameter bounds assume it.
#pragma once
#include <vector>

#include <Eigen/Cholesky>
#include <Eigen/Dense>

namespace vibcon::calibrate {

struct GpHyperparameters {
  std::vector<double> length_scales;  // one per input column
  double signal_sd = 1.0;             // prior standard deviation of the function
  double nugget_sd = 0.0;             // noise beyond each point's own, the same for all
};

struct GpTrainingData {
  Eigen::MatrixXd inputs;   // one row per point
  Eigen::VectorXd targets;  // one per point
  Eigen::VectorXd noise_sd; // one per point: the target's own standard error
};

// Bounds of the search (scaled units): length scales 0.05-50, signal 0.01-100, nugget 1e-4-10.
struct GpBounds {
  static constexpr double min_length = 0.05, max_length = 50.0;
  static constexpr double min_signal = 0.01, max_signal = 100.0;
  static constexpr double min_nugget = 1e-4, max_nugget = 10.0;
};

// k(a, b) = signal_sd^2 exp(-|(a - b) / length|^2 / 2).
double gp_kernel(const GpHyperparameters& h, const Eigen::VectorXd& a, const Eigen::VectorXd& b);

// log p(targets | inputs, h); -infinity when the covariance is not positive definite.
double gp_log_marginal_likelihood(const GpTrainingData& data, const GpHyperparameters& h);

// d log p / d log(parameter): one per length scale, then the signal, then the nugget.
// InputError when the covariance is not positive definite.
std::vector<double> gp_log_likelihood_gradient(const GpTrainingData& data, const GpHyperparameters& h);

class GaussianProcess {
 public:
  // InputError when the shapes disagree, there is no point, or the covariance is singular.
  GaussianProcess(GpTrainingData data, GpHyperparameters h);
  double mean(const Eigen::VectorXd& x) const;
  // Of the function at x (its noise-free value), not of a new noisy observation.
  double standard_deviation(const Eigen::VectorXd& x) const;
  const GpTrainingData& data() const { return data_; }
  const GpHyperparameters& hyperparameters() const { return h_; }

 private:
  Eigen::VectorXd covariances(const Eigen::VectorXd& x) const;
  GpTrainingData data_;
  GpHyperparameters h_;
  Eigen::LLT<Eigen::MatrixXd> llt_;
  Eigen::VectorXd alpha_;  // K^-1 targets
};

struct GpFitSettings {
  int starts = 6;                    // the first from unit length scales, the rest at random
  unsigned seed = 1;
  int evaluations_per_start = 3000;
};

// The hyperparameters of the highest log marginal likelihood over all starts; InputError for
// settings out of range or no point.
GpHyperparameters fit_gp_hyperparameters(const GpTrainingData& data, const GpFitSettings& settings);

}  // namespace vibcon::calibrate
