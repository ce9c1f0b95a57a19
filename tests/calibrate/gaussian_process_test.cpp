// Gaussian-process regression against closed forms: one training point, the exact gradient of
// the likelihood against finite differences, interpolation without noise and the prior far
// away, and the hyperparameter search turning off an input the targets do not depend on.
#include <catch2/catch.hpp>

#include <cmath>
#include <numbers>
#include <random>

#include "calibrate/gaussian_process.hpp"
#include "core/input_error.hpp"

using namespace vibcon;
using namespace vibcon::calibrate;

namespace {
GpTrainingData one_point(double x, double y, double noise) {
  GpTrainingData d;
  d.inputs = Eigen::MatrixXd::Constant(1, 1, x);
  d.targets = Eigen::VectorXd::Constant(1, y);
  d.noise_sd = Eigen::VectorXd::Constant(1, noise);
  return d;
}

Eigen::VectorXd at(double x) { return Eigen::VectorXd::Constant(1, x); }

// 40 seeded points in the unit square with y = sin(2 pi x0): the second input is irrelevant.
GpTrainingData sine_of_first_input() {
  std::mt19937_64 random(7);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  GpTrainingData d;
  d.inputs.resize(40, 2);
  d.targets.resize(40);
  d.noise_sd = Eigen::VectorXd::Constant(40, 0.01);
  for (int i = 0; i < 40; ++i) {
    d.inputs(i, 0) = u(random);
    d.inputs(i, 1) = u(random);
    d.targets[i] = std::sin(2.0 * std::numbers::pi * d.inputs(i, 0));
  }
  return d;
}
}  // namespace

TEST_CASE("gaussian process: one training point gives the closed-form mean, deviation and likelihood",
          "[calibrate][gp]") {
  const GpHyperparameters h{{0.5}, 2.0, 0.3};
  const double noise = 0.4, y = 1.7, x1 = 0.2;
  const GaussianProcess gp(one_point(x1, y, noise), h);
  const double v = 4.0 + 0.3 * 0.3 + noise * noise;  // signal^2 + nugget^2 + noise^2
  for (double x : {0.2, 0.5, 1.1}) {
    const double k = 4.0 * std::exp(-0.5 * std::pow((x - x1) / 0.5, 2));
    CHECK(gp.mean(at(x)) == Approx(k * y / v).epsilon(1e-12));
    CHECK(gp.standard_deviation(at(x)) == Approx(std::sqrt(4.0 - k * k / v)).epsilon(1e-12));
  }
  CHECK(gp_log_marginal_likelihood(one_point(x1, y, noise), h) ==
        Approx(-0.5 * y * y / v - 0.5 * std::log(v) - 0.5 * std::log(2.0 * std::numbers::pi)).epsilon(1e-12));
}

TEST_CASE("gaussian process: the likelihood gradient is that of finite differences", "[calibrate][gp]") {
  GpTrainingData d = sine_of_first_input();
  d.noise_sd.array() = 0.05;
  const GpHyperparameters h{{0.3, 0.8}, 0.9, 0.2};
  const std::vector<double> g = gp_log_likelihood_gradient(d, h);
  REQUIRE(g.size() == 4);
  auto with_log_step = [&](size_t k, double step) {
    GpHyperparameters s = h;
    if (k < 2) s.length_scales[k] *= std::exp(step);
    if (k == 2) s.signal_sd *= std::exp(step);
    if (k == 3) s.nugget_sd *= std::exp(step);
    return gp_log_marginal_likelihood(d, s);
  };
  for (size_t k = 0; k < 4; ++k) {
    INFO("log hyperparameter " << k);
    const double fd = (with_log_step(k, 1e-5) - with_log_step(k, -1e-5)) / 2e-5;
    CHECK(g[k] == Approx(fd).epsilon(1e-5).margin(1e-6));
  }
}

TEST_CASE("gaussian process: without noise it passes through its points and far away it is the prior",
          "[calibrate][gp]") {
  GpTrainingData d;
  d.inputs.resize(3, 1);
  d.inputs << 0.0, 0.4, 1.0;
  d.targets.resize(3);
  d.targets << 1.0, -2.0, 0.5;
  d.noise_sd = Eigen::VectorXd::Zero(3);
  const GaussianProcess gp(d, GpHyperparameters{{0.3}, 1.5, 1e-6});
  for (int i = 0; i < 3; ++i) {
    CHECK(gp.mean(at(d.inputs(i, 0))) == Approx(d.targets[i]).margin(1e-5));
    CHECK(gp.standard_deviation(at(d.inputs(i, 0))) < 1e-4);
  }
  CHECK(std::abs(gp.mean(at(10.0))) < 1e-12);
  CHECK(gp.standard_deviation(at(10.0)) == Approx(1.5).epsilon(1e-9));
}

TEST_CASE("gaussian process: the hyperparameter search turns off an input the data do not depend on",
          "[calibrate][gp]") {
  const GpTrainingData d = sine_of_first_input();
  const GpHyperparameters h = fit_gp_hyperparameters(d, GpFitSettings{});
  INFO("length scales " << h.length_scales[0] << ", " << h.length_scales[1]);
  // A sine of period 1 has a length scale of about a sixth of it; the dead input's runs long.
  CHECK(h.length_scales[0] > 0.08);
  CHECK(h.length_scales[0] < 0.4);
  CHECK(h.length_scales[1] > 10.0 * h.length_scales[0]);
  CHECK(gp_log_marginal_likelihood(d, h) > gp_log_marginal_likelihood(d, GpHyperparameters{{1.0, 1.0}, 1.0, 0.1}));
  const GaussianProcess gp(d, h);
  for (double x : {0.1, 0.35, 0.8}) {
    Eigen::VectorXd p(2);
    p << x, 0.5;
    CHECK(gp.mean(p) == Approx(std::sin(2.0 * std::numbers::pi * x)).margin(0.05));
  }
  CHECK(fit_gp_hyperparameters(d, GpFitSettings{}).length_scales == h.length_scales);  // seeded: the same
}

TEST_CASE("gaussian process: bad training data and settings are refused", "[calibrate][gp]") {
  GpTrainingData d = one_point(0.0, 1.0, 0.1);
  d.noise_sd[0] = -1.0;
  CHECK_THROWS_AS(GaussianProcess(d, GpHyperparameters{{1.0}, 1.0, 0.0}), InputError);
  CHECK_THROWS_AS(GaussianProcess(one_point(0.0, 1.0, 0.1), GpHyperparameters{{1.0, 1.0}, 1.0, 0.0}), InputError);
  GpFitSettings s;
  s.starts = 0;
  CHECK_THROWS_AS(fit_gp_hyperparameters(one_point(0.0, 1.0, 0.1), s), InputError);
}
