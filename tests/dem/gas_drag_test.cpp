// The pore gas: Darcy's law with the Carman-Kozeny permeability, layer by layer, against its
// closed forms; no force without gas or without relative motion; and a loose lattice falling
// through the gas reaches the terminal velocity where the drag carries its weight.
#include <catch2/catch.hpp>

#include <cmath>
#include <vector>

#include "dem/gas_drag.hpp"
#include "dem_test_support.hpp"

using Catch::Matchers::WithinAbs;
using Catch::Matchers::WithinRel;
using namespace vibcon;
using namespace vibcon::dem;
using namespace vibcon::dem::testing;

namespace {

constexpr double d = 0.1e-3, r = 0.05e-3;
const double particle_volume = 4.0 / 3.0 * units::pi * r * r * r;

// A lattice of spacing s filling [-hl, hl] x [-hw, hw] in x and y, `layers` layers from z0 up.
void add_lattice(Particles& p, double hl, double hw, double s, double z0, int layers, double vz) {
  const int nx = static_cast<int>(std::lround(2 * hl / s)), ny = static_cast<int>(std::lround(2 * hw / s));
  for (int k = 0; k < layers; ++k)
    for (int i = 0; i < nx; ++i)
      for (int j = 0; j < ny; ++j) {
        p.add(-hl + (i + 0.5) * s, -hw + (j + 0.5) * s, z0 + (k + 0.5) * s, r, 2648.0, static_cast<std::int32_t>(p.size()));
        p.vz.back() = vz;
      }
}

// Darcy's force on one sphere of a layer of solid fraction phi whose solids move at v.
double darcy_force(double mu, double phi, double v) {
  return -mu / GasDrag::permeability_m2(phi, d) * v / phi * particle_volume;
}

}  // namespace

TEST_CASE("Carman-Kozeny: k = d^2 (1 - phi)^3 / (180 phi^2)", "[dem][gas]") {
  CHECK_THAT(GasDrag::permeability_m2(0.6, d), WithinRel(1e-8 * 0.064 / (180 * 0.36), 1e-12));
  // Denser is tighter; the 0.1 mm sand at 0.6 lets 9.9e-12 m2 through.
  CHECK(GasDrag::permeability_m2(0.62, d) < GasDrag::permeability_m2(0.6, d));
  CHECK_THAT(GasDrag::permeability_m2(0.6, d), WithinRel(9.8765e-12, 1e-4));
}

TEST_CASE("each layer feels Darcy's force for its own solid fraction and velocity", "[dem][gas]") {
  Scenario s = test_scenario(9.8);
  s.environment.gas_viscosity_pa_s = 1.8e-5;
  const double hl = 1e-3, hw = 0.5e-3;  // two columns of 1 mm x 1 mm on the smooth floor
  GasDrag gas(s, hl, hw, true, true);
  REQUIRE(gas.active());
  REQUIRE(gas.columns_x() == 2);
  REQUIRE(gas.columns_y() == 1);
  REQUIRE(gas.layer_height_m() == 2 * d);
  Particles p;
  // Spacing 0.2 mm: one lattice layer per gas layer, 25 spheres per column and layer.
  add_lattice(p, hl, hw, 0.2e-3, 0.0, 3, -0.01);
  const double phi = 25 * particle_volume / (1e-3 * 1e-3 * 0.2e-3);
  std::vector<double> fz;
  gas.compute(p, 0.0, 0.0, 0.0, fz);
  REQUIRE(fz.size() == p.size());
  for (double f : fz) CHECK_THAT(f, WithinRel(darcy_force(1.8e-5, phi, -0.01), 1e-12));
  CHECK(fz[0] > 0.0);  // a falling bed is held up: the gas must leave through it
  // The same bed moving with the floor: no flow through the pores, no force.
  gas.compute(p, 0.0, 0.0, -0.01, fz);
  for (double f : fz) CHECK(f == 0.0);
  // The trough shifted along x by any amount (the columns move with it) changes nothing.
  std::vector<double> shifted;
  gas.compute(p, 0.37e-3, 0.0, 0.0, shifted);
  gas.compute(p, 0.0, 0.0, 0.0, fz);
  for (std::size_t i = 0; i < fz.size(); ++i) CHECK_THAT(shifted[i], WithinRel(fz[i], 1e-12));
  // A vacuum: nothing.
  Scenario vacuum = s;
  vacuum.environment.gas_viscosity_pa_s = 0.0;
  GasDrag none(vacuum, hl, hw, true, true);
  CHECK_FALSE(none.active());
  none.compute(p, 0.0, 0.0, 0.0, fz);
  for (double f : fz) CHECK(f == 0.0);
}

TEST_CASE("in the fins' valleys the open volume is the sawtooth's", "[dem][gas]") {
  Scenario s = test_scenario(9.8);
  s.trough.fins = FinProfile::sawtooth(2.0, 0.5, 0.4e-3);  // pitch 1 mm, layers of 0.2 mm
  s.environment.gas_viscosity_pa_s = 1.8e-5;
  GasDrag gas(s, 0.5e-3, 0.5e-3, true, true);
  Particles p;
  // Five spheres in the lowest layer of the one column, where a quarter of the volume is open.
  for (int i = 0; i < 5; ++i) p.add(-0.4e-3 + i * 0.2e-3, 0.0, 0.1e-3, r, 2648.0, i);
  for (double& v : p.vz) v = 0.02;
  std::vector<double> fz;
  gas.compute(p, 0.0, 0.0, 0.0, fz);
  const double phi = 5 * particle_volume / (1e-3 * 1e-3 * 0.2e-3 * 0.25);
  CHECK_THAT(fz[0], WithinRel(darcy_force(1.8e-5, phi, 0.02), 1e-12));
}

TEST_CASE("a loose lattice falling through the gas reaches v_t = rho_p g d^2 (1-phi)^3 / (180 mu phi)", "[dem][gas]") {
  // A viscous gas (1e-3 Pa s) makes the time constant 2 ms, so 12 ms reach v_t within 0.3 %.
  Scenario s = test_scenario(9.8);
  s.environment.gas_viscosity_pa_s = 1e-3;
  DemSettings settings;
  settings.periodic = true;
  settings.periodic_pitches = 3;  // smooth floor: 3 mm x 1 mm
  auto sys = make_system(s, 2e-7, settings);
  add_lattice(sys->particles(), 1.5e-3, 0.5e-3, 0.2e-3, 1.0e-3, 4, 0.0);
  sys->initialise();
  const double phi = 25 * particle_volume / (1e-3 * 1e-3 * 0.2e-3);
  const double v_t = 2648.0 * 9.8 * d * d * std::pow(1 - phi, 3) / (180 * 1e-3 * phi);
  const double tau = v_t / 9.8;
  for (int k = 0; k < 60000; ++k) sys->step();
  const Particles& p = sys->particles();
  const double expected = -v_t * (1.0 - std::exp(-sys->time() / tau));
  for (std::size_t i = 0; i < p.size(); ++i) {
    CHECK_THAT(p.vz[i], WithinRel(expected, 1e-3));
    CHECK_THAT(p.vx[i], WithinAbs(0.0, 1e-15));  // along the trough the gas does nothing
  }
  // Without the gas the same lattice falls freely.
  Scenario vacuum = s;
  vacuum.environment.gas_viscosity_pa_s = 0.0;
  auto free_fall = make_system(vacuum, 2e-7, settings);
  add_lattice(free_fall->particles(), 1.5e-3, 0.5e-3, 0.2e-3, 1.0e-3, 4, 0.0);
  free_fall->initialise();
  for (int k = 0; k < 1000; ++k) free_fall->step();
  CHECK_THAT(free_fall->particles().vz[0], WithinRel(-9.8 * free_fall->time(), 1e-9));
}
