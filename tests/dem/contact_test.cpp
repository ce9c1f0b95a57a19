// Normal impacts against theory: restitution equals e at every speed (this damping law makes
// it speed independent), the contact lasts as long as Hertz predicts, momentum is conserved.
#include <catch2/catch.hpp>

#include <cmath>

#include "core/input_error.hpp"
#include "dem/time_step.hpp"
#include "dem_test_support.hpp"

using namespace vibcon;
using namespace vibcon::dem;
using namespace vibcon::dem::testing;
using Catch::Matchers::WithinRel;

namespace {

constexpr double r = 0.05e-3;

struct Impact {
  double restitution;
  double duration_s;
};

double particle_mass(const Scenario& s) {
  return s.material.particle_density_kg_m3 * 4.0 / 3.0 * M_PI * r * r * r;
}

// Sphere falling straight onto the smooth floor at speed v (no gravity).
Impact wall_impact(double e, double v) {
  Scenario s = test_scenario();
  s.material.restitution_pw = e;
  const double tc = hertz_contact_time(particle_mass(s), r, s.material.effective_youngs_pw(), v);
  auto sys = make_system(s, tc / 400.0);
  add_particle(*sys, {0, 0, r + 1e-9}, {0, 0, -v});
  sys->initialise();
  long in_contact = 0;
  bool touched = false;
  for (long k = 0; k < 100000; ++k) {
    sys->step();
    const bool now = sys->particles().fz[0] != 0.0;
    touched = touched || now;
    in_contact += now;
    if (touched && !now) break;
  }
  return {sys->particles().vz[0] / v, in_contact * sys->time_step()};
}

// Two spheres approaching head on along x at +-v/2 (relative speed v), high above the floor.
Impact pair_impact(double e, double v, double* momentum_error = nullptr) {
  Scenario s = test_scenario();
  s.material.restitution_pp = e;
  const double m = particle_mass(s);
  const double tc = hertz_contact_time(0.5 * m, 0.5 * r, s.material.effective_youngs_pp(), v);
  auto sys = make_system(s, tc / 400.0);
  add_particle(*sys, {-r - 1e-9, 0, 2e-3}, {0.5 * v, 0, 0});
  add_particle(*sys, {r + 1e-9, 1e-6, 2e-3}, {-0.5 * v, 0, 0}, r);
  sys->initialise();
  long in_contact = 0;
  bool touched = false;
  for (long k = 0; k < 100000; ++k) {
    sys->step();
    const bool now = !sys->pair_normal().empty() && sys->pair_normal()[0] != 0.0;
    touched = touched || now;
    in_contact += now;
    if (touched && !now) break;
  }
  const Particles& p = sys->particles();
  const std::size_t a = index_of(*sys, 0), b = index_of(*sys, 1);
  if (momentum_error) {
    const double px = p.mass[a] * p.vx[a] + p.mass[b] * p.vx[b];
    const double py = p.mass[a] * p.vy[a] + p.mass[b] * p.vy[b];
    *momentum_error = std::hypot(px, py) / (m * v);
  }
  return {(p.vx[b] - p.vx[a]) / v, in_contact * sys->time_step()};
}

}  // namespace

TEST_CASE("sphere-wall restitution equals e from 0.01 to 1 m/s") {
  for (double e : {0.3, 0.6, 0.9})
    for (double v : {0.01, 0.1, 1.0}) {
      INFO("e = " << e << ", v = " << v);
      CHECK_THAT(wall_impact(e, v).restitution, WithinRel(e, 0.02));
    }
}

TEST_CASE("sphere-sphere restitution equals e from 0.01 to 1 m/s") {
  for (double e : {0.3, 0.6, 0.9})
    for (double v : {0.01, 0.1, 1.0}) {
      INFO("e = " << e << ", v = " << v);
      CHECK_THAT(pair_impact(e, v).restitution, WithinRel(e, 0.02));
    }
}

TEST_CASE("contact duration at e = 0.99 matches Hertz theory") {
  const Scenario s = test_scenario();
  const double m = particle_mass(s);
  for (double v : {0.01, 0.3}) {
    INFO("v = " << v);
    CHECK_THAT(wall_impact(0.99, v).duration_s,
               WithinRel(hertz_contact_time(m, r, s.material.effective_youngs_pw(), v), 0.03));
    CHECK_THAT(pair_impact(0.99, v).duration_s,
               WithinRel(hertz_contact_time(0.5 * m, 0.5 * r, s.material.effective_youngs_pp(), v), 0.03));
  }
}

TEST_CASE("pair collisions conserve momentum to round-off") {
  double err = 1.0;
  pair_impact(0.6, 0.2, &err);
  CHECK(err < 1e-13);
}

TEST_CASE("Rayleigh step of the paper's material is 1.235e-6 s") {
  const Scenario s = paper_scenario();
  CHECK_THAT(rayleigh_time_step(s), WithinRel(1.235e-6, 0.002));
  // The paper's 0.25 dt_R passes the safety check; ten times more is refused.
  DemSettings d;
  CHECK_NOTHROW(checked_time_step(s, d, 2e-3));
  d.rayleigh_fraction = 0.0;
  d.time_step_s = 2.5 * rayleigh_time_step(s);
  CHECK_THROWS_AS(checked_time_step(s, d, 2e-3), InputError);
}
