// A sphere on an incline against rigid-body theory: rolling without slip at 5/7 g sin(theta)
// below tan(theta) = 7/2 mu, sliding at g (sin - mu cos) above; with rolling resistance it
// holds while tan(theta) <= mu_r and rolls at 5/7 g (sin - mu_r cos) above.
#include <catch2/catch.hpp>

#include <cmath>

#include "core/units.hpp"
#include "dem/time_step.hpp"
#include "dem_test_support.hpp"

using namespace vibcon;
using namespace vibcon::dem;
using namespace vibcon::dem::testing;
using Catch::Matchers::WithinRel;

namespace {

constexpr double r = 0.05e-3, g = 9.8;

struct Motion {
  double acceleration;  // along the incline, down positive
  double slip;          // |v - omega r| / |v| at the end
  double travel;        // distance travelled down the incline
};

// Sphere placed at rest on the smooth floor; the acceleration is measured between 10 and 40 ms,
// after the normal contact has settled.
Motion roll(double incline_deg, double mu, double mu_r) {
  Scenario s = test_scenario(g, incline_deg);
  s.material.friction_pw = mu;
  s.material.rolling_pw = mu_r;
  auto sys = make_system(s, 0.25 * rayleigh_time_step(s));
  add_particle(*sys, {0, 0, r}, {0, 0, 0});
  sys->initialise();
  const Particles& p = sys->particles();
  double v1 = 0.0, t1 = 0.0;
  while (sys->time() < 0.040) {
    sys->step();
    if (t1 == 0.0 && sys->time() >= 0.010) {
      v1 = p.vx[0];
      t1 = sys->time();
    }
  }
  const double v2 = p.vx[0];
  const double a = -(v2 - v1) / (sys->time() - t1);  // +x is uphill
  const double slip = std::abs(std::abs(p.vx[0]) - std::abs(p.wy[0]) * r) / std::max(std::abs(p.vx[0]), 1e-30);
  return {a, slip, -p.x[0]};
}

double sind(double deg) { return std::sin(units::deg_to_rad(deg)); }
double cosd(double deg) { return std::cos(units::deg_to_rad(deg)); }

}  // namespace

TEST_CASE("below tan(theta) = 7/2 mu a sphere rolls without slip at 5/7 g sin(theta)") {
  for (double theta : {5.0, 20.0}) {
    INFO("theta = " << theta);
    const Motion m = roll(theta, 0.6, 0.0);
    CHECK_THAT(m.acceleration, WithinRel(5.0 / 7.0 * g * sind(theta), 0.02));
    CHECK(m.slip < 0.01);
  }
}

TEST_CASE("above tan(theta) = 7/2 mu a sphere slides at g (sin - mu cos)") {
  const double mu = 0.1, theta = 30.0;  // tan 30 = 0.577 > 0.35
  const Motion m = roll(theta, mu, 0.0);
  CHECK_THAT(m.acceleration, WithinRel(g * (sind(theta) - mu * cosd(theta)), 0.02));
  CHECK(m.slip > 0.1);
}

TEST_CASE("rolling resistance holds a sphere while tan(theta) <= mu_r and lets it roll above") {
  const double mu_r = 0.1;  // tan(5.71 deg)
  const Motion held = roll(5.0, 0.6, mu_r);
  CHECK(std::abs(held.acceleration) < 1e-3 * g);
  CHECK(held.travel < 0.01 * r);
  const Motion rolling = roll(10.0, 0.6, mu_r);
  CHECK_THAT(rolling.acceleration, WithinRel(5.0 / 7.0 * g * (sind(10.0) - mu_r * cosd(10.0)), 0.02));
}
