// Conservation with e = 1 and no friction: the total energy (kinetic plus the Hertz elastic
// energy of the overlaps) of spheres bouncing in a closed box drifts < 0.1% over many
// collisions, and the bed's kinetic energy is not conserved once e < 1 (the test can fail).
#include <catch2/catch.hpp>

#include <cmath>

#include "dem/rng.hpp"
#include "dem/time_step.hpp"
#include "dem_test_support.hpp"

using namespace vibcon;
using namespace vibcon::dem;
using namespace vibcon::dem::testing;

namespace {

constexpr double r = 0.05e-3;

// Hertz elastic energy 8/15 E* sqrt(R*) delta^(5/2) of every overlap.
double elastic_energy(const DemSystem& sys) {
  const Particles& p = sys.particles();
  const Material& m = sys.scenario().material;
  double e = 0.0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    for (std::size_t j = i + 1; j < p.size(); ++j) {
      const double d = norm(p.position(i) - p.position(j));
      const double delta = p.radius[i] + p.radius[j] - d;
      const double r_eff = p.radius[i] * p.radius[j] / (p.radius[i] + p.radius[j]);
      if (delta > 0) e += 8.0 / 15.0 * m.effective_youngs_pp() * std::sqrt(r_eff) * std::pow(delta, 2.5);
    }
    WallContact wc[max_wall_contacts];
    const int n = sys.walls().contacts(p.position(i), p.radius[i], wc, max_wall_contacts);
    for (int a = 0; a < n; ++a)
      e += 8.0 / 15.0 * m.effective_youngs_pw() * std::sqrt(p.radius[i]) * std::pow(wc[a].overlap, 2.5);
  }
  return e;
}

// 64 spheres with random velocities up to 0.1 m/s per axis (the drive's peak speed) in a closed 1 x 1 x 1 mm box, no gravity.
std::unique_ptr<DemSystem> gas(double restitution, double friction) {
  Scenario s = test_scenario();
  s.trough.length_m = 1e-3;
  s.trough.width_m = 1e-3;
  s.trough.cover_height_m = 1e-3;
  s.material.restitution_pp = s.material.restitution_pw = restitution;
  s.material.friction_pp = s.material.friction_pw = friction;
  s.material.rolling_pp = s.material.rolling_pw = 0.0;
  auto sys = make_system(s, 0.25 * rayleigh_time_step(s));
  int id = 0;
  for (int ix = 0; ix < 4; ++ix)
    for (int iy = 0; iy < 4; ++iy)
      for (int iz = 0; iz < 4; ++iz, ++id) {
        auto u = [&](int k) { return 2.0 * uniform01(7, RngStream::Jitter, id, k) - 1.0; };
        add_particle(*sys, {-0.375e-3 + ix * 0.25e-3, -0.375e-3 + iy * 0.25e-3, 0.125e-3 + iz * 0.25e-3},
                     {0.1 * u(0), 0.1 * u(1), 0.1 * u(2)}, r);
      }
  sys->initialise();
  return sys;
}

}  // namespace

TEST_CASE("elastic frictionless spheres in a closed box conserve energy within 0.1%") {
  auto sys = gas(1.0, 0.0);
  const double e0 = sys->kinetic_energy() + elastic_energy(*sys);
  double worst = 0.0;
  long pair_contacts = 0;
  for (int k = 0; k < 40; ++k) {  // 40 x 1 ms: each sphere crosses the box a few times
    for (int s = 0; s < 3300; ++s) {
      sys->step();
      if (s % 50 == 0)
        for (double f : sys->pair_normal()) pair_contacts += f != 0.0;
    }
    const double e = sys->kinetic_energy() + elastic_energy(*sys);
    worst = std::max(worst, std::abs(e / e0 - 1.0));
  }
  INFO("sampled pair contacts " << pair_contacts);
  CHECK(pair_contacts > 100);  // many collisions happened
  CHECK(worst < 1e-3);
}

TEST_CASE("with e = 0.6 the same box loses most of its energy") {
  auto sys = gas(0.6, 0.6);
  const double e0 = sys->kinetic_energy();
  for (int s = 0; s < 40 * 3300; ++s) sys->step();
  CHECK(sys->kinetic_energy() < 0.2 * e0);
}
