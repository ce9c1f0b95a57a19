// The shared steady-state detector on sequences whose answer is known: a periodic orbit after
// a transient, stationary noise whose mean and error are known, a drift that never settles,
// the early stop of a confined body, and the warm-up.
#include <catch2/catch.hpp>

#include <cmath>
#include <random>

#include "core/input_error.hpp"
#include "core/metrics.hpp"
#include "models/steady_state.hpp"

using namespace vibcon;

namespace {
const auto never = [](int) { return false; };
}

TEST_CASE("a periodic orbit after a transient is found with its multiple and measured over it", "[models][steady]") {
  PredictOptions o;
  SteadyStateDetector d(o, 0.02);
  // Period-2 orbit from period 10 on: displacements alternate 3 and 1 (mean 2).
  int p = 0;
  for (;; ++p) {
    const double x = p < 10 ? 10.0 - p : (p % 2 ? 3.0 : 1.0);
    const int done = p + 1;
    if (d.add_period(x, [&](int m) { return done > 11 && m == 2; })) break;
  }
  CHECK(d.multiple() == 2);
  CHECK(d.steady());
  CHECK(d.periods() == 12);
  const SteadyWindow w = d.window();
  CHECK(w.end - w.begin == 2);
  CHECK(w.mean_m == Approx(2.0));
  CHECK(w.standard_error_m == 0.0);
}

TEST_CASE("stationary noise converges on block means with the error of the mean", "[models][steady]") {
  PredictOptions o;
  o.max_periods = 100000;
  const double period = 0.02, mean = 1e-4, sigma = 2e-5;  // 5 mm/s, 1 mm/s per period
  SteadyStateDetector d(o, period);
  std::mt19937_64 rng(7);
  std::normal_distribution<double> noise(mean, sigma);
  while (!d.add_period(noise(rng), never)) {}
  CHECK(d.converged());
  CHECK(d.multiple() == 0);
  CHECK(d.periods() % SteadyStateDetector::block == 0);
  const SteadyWindow w = d.window();
  const int n = w.end - w.begin;
  CHECK(n == d.periods() - (d.periods() / 5 / 10) * 10);
  // Converged: the error is within 2 % of the mean (or the velocity floor), and the mean is
  // within four such errors of the truth.
  CHECK(w.standard_error_m <= 0.02 * std::abs(w.mean_m) + 1e-15);
  CHECK(std::abs(w.mean_m - mean) < 4.0 * w.standard_error_m);
  // Block means of independent periods: the error is sigma / sqrt(n) within sampling noise.
  CHECK(w.standard_error_m == Approx(sigma / std::sqrt(n)).epsilon(0.5));
}

TEST_CASE("a drift that never settles runs to the cap and is not steady", "[models][steady]") {
  PredictOptions o;
  o.max_periods = 250;
  SteadyStateDetector d(o, 0.02);
  for (int p = 1;; ++p)
    if (d.add_period(1e-6 * p * p, never)) break;
  CHECK(d.periods() == 250);
  CHECK_FALSE(d.steady());
  CHECK(d.window().begin == 50);  // the first fifth dropped, in whole blocks
}

TEST_CASE("a zero-mean sequence converges on the velocity floor, and a confined body stops early", "[models][steady]") {
  PredictOptions o;
  const double period = 0.02;
  SteadyStateDetector d(o, period);
  // Displacements far below the stationary threshold: converged at the first chance (60).
  int p = 0;
  while (!d.add_period(((p++ % 2) ? 1.0 : -1.0) * 1e-3 * stationary_velocity_m_s * period, never)) {}
  CHECK(d.converged());
  CHECK(d.periods() == SteadyStateDetector::block * SteadyStateDetector::min_blocks);

  SteadyStateDetector e(o, period);
  std::mt19937_64 rng(3);
  std::normal_distribution<double> noisy(0.0, 1e-4);
  int begin_seen = -1;
  while (!e.add_period(noisy(rng), never, [&](int begin) { begin_seen = begin; return true; })) {}
  CHECK(e.periods() == 60);
  CHECK(begin_seen == 10);
}

TEST_CASE("nothing is decided during the warm-up, and bad caps are refused", "[models][steady]") {
  PredictOptions o;
  o.min_periods = 8;
  SteadyStateDetector d(o, 0.02);
  int calls = 0;
  while (!d.add_period(1.0, [&](int) { ++calls; return true; })) {}
  CHECK(d.periods() == 8);
  CHECK(d.multiple() == 1);
  o.min_periods = 5;
  o.max_periods = 4;
  CHECK_THROWS_AS(SteadyStateDetector(o, 0.02), InputError);
}
