// The CVODE wrapper against closed forms: a harmonic oscillator stepped one internal step at a
// time and read off the interpolant between steps matches cos/sin; the work limit ends a run
// that would need more steps than allowed, with a message that says so.
#include <catch2/catch.hpp>

#include <cmath>

#include "models/cvode_integrator.hpp"

using namespace vibcon;

namespace {
// y'' = -w^2 y as (y, y'), from (1, 0): y = cos(w t).
void start_oscillator(CvodeIntegrator& c, double w) {
  const double y0[2] = {1.0, 0.0};
  c.start(
      0.0, y0, [w](double, const double* y, double* yd) { yd[0] = y[1]; yd[1] = -w * w * y[0]; }, 0,
      [](double, const double*, double*) {});
}
}  // namespace

TEST_CASE("one internal step at a time, the interpolant between steps follows the exact solution", "[models][cvode]") {
  const double w = 2.0 * M_PI * 5.0;
  CvodeIntegrator c(2, 1e-10, {1e-12, 1e-10}, 0.01);
  start_oscillator(c, w);
  double y[2], yi[2];
  double t_before = 0.0;
  int samples = 0;
  while (t_before < 1.0) {
    const auto step = c.advance_one_step(1.0, y);
    CHECK(y[0] == Approx(std::cos(w * step.t)).margin(1e-6));
    const double mid = 0.5 * (t_before + step.t);
    c.interpolate(mid, yi);
    CHECK(yi[0] == Approx(std::cos(w * mid)).margin(1e-6));
    CHECK(yi[1] == Approx(-w * std::sin(w * mid)).margin(1e-4));
    t_before = step.t;
    ++samples;
  }
  CHECK(t_before == 1.0);  // the stop time is hit exactly
  CHECK(samples > 10);
}

TEST_CASE("the work limit ends a run that needs more steps than allowed", "[models][cvode]") {
  CvodeIntegrator c(2, 1e-10, {1e-12, 1e-10}, 1e-4);
  c.set_max_total_steps(500);
  start_oscillator(c, 2.0 * M_PI * 50.0);
  double y[2];
  CHECK_THROWS_WITH(c.advance(1.0, 1.0, y), Catch::Contains("work limit"));
}
