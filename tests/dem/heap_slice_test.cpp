// The heap slice: a heap scene periodic across its width. Spheres meet across the periodic
// boundary as if it were not there (a head-on elastic collision swaps their velocities), the
// side walls are gone while the end walls stay, a poured slice settles with every grain and
// stands at a frictional angle of repose (fitted along x, the ridge's slope), and set-ups that cannot work are refused with the field named.
#include <catch2/catch.hpp>

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "core/input_error.hpp"
#include "dem/run.hpp"
#include "dem/time_step.hpp"
#include "dem_test_support.hpp"

using namespace vibcon;
using namespace vibcon::dem;
using namespace vibcon::dem::testing;
namespace fs = std::filesystem;

namespace {

constexpr double r = 0.05e-3;

DemSettings slice_settings(double width_m) {
  DemSettings d;
  d.slice_width_m = width_m;
  return d;
}

}  // namespace

TEST_CASE("two spheres collide head-on across the slice's periodic boundary") {
  Scenario s = test_scenario();  // no gravity, smooth floor
  s.material.restitution_pp = 1.0;
  s.material.friction_pp = 0.0;
  s.material.rolling_pp = 0.0;
  const double width = 0.5e-3, speed = 0.05;
  auto sys = make_system(s, 0.1 * rayleigh_time_step(s), slice_settings(width));
  // 0.36 mm apart inside the slice, 0.14 mm apart across its boundary: they can only meet
  // through the boundary, flying apart inside the slice.
  add_particle(*sys, {0.0, 0.18e-3, 0.3e-3}, {0.0, speed, 0.0}, r);
  add_particle(*sys, {0.0, -0.18e-3, 0.3e-3}, {0.0, -speed, 0.0}, r);
  sys->initialise();
  const double flight_s = 0.04e-3 / (2.0 * speed);  // the gap to close, then the contact
  while (sys->time() < 3.0 * flight_s) sys->step();
  const Particles& p = sys->particles();
  const std::size_t a = index_of(*sys, 0), b = index_of(*sys, 1);
  INFO("v_y after: " << p.vy[a] << ", " << p.vy[b] << " m/s");
  // Equal masses, e = 1, no friction: the velocities swap.
  CHECK(p.vy[a] == Approx(-speed).epsilon(1e-3));
  CHECK(p.vy[b] == Approx(speed).epsilon(1e-3));
  CHECK(p.vy[a] + p.vy[b] == Approx(0.0).margin(1e-9));
}

TEST_CASE("a slice has no side walls, and its end walls stay") {
  Scenario s = test_scenario();
  const TroughWalls slice(s, false, true), whole(s, false, false);
  const double half_width = 0.5 * s.trough.width_m, half_length = 0.5 * s.trough.length_m;
  WallContact wc[max_wall_contacts];
  const V3 at_side{0.0, half_width - 0.5 * r, 0.3e-3}, at_end{-half_length + 0.5 * r, 0.0, 0.3e-3};
  CHECK(whole.contacts(at_side, r, wc, max_wall_contacts) == 1);
  CHECK(slice.contacts(at_side, r, wc, max_wall_contacts) == 0);
  CHECK(slice.clear_of_walls(at_side, r));
  CHECK(slice.contacts(at_end, r, wc, max_wall_contacts) == 1);
  CHECK_FALSE(slice.clear_of_walls(at_end, r));
}

TEST_CASE("a poured slice settles, keeps every grain and stands at a frictional angle of repose") {
  Scenario s = paper_scenario();
  s.material.particle_shear_modulus_pa = 5e6;  // softer sand: a 3x longer step
  s.bed.particle_count = 300;
  s.trough.length_m = 10e-3;
  s.trough.width_m = 2e-3;
  DemSettings d = slice_settings(0.4e-3);
  d.hopper_radius_m = 0.5e-3;  // the slab's half-length along x
  d.settle_ke_ratio = 1e-4;
  d.settle_hold_time_s = 1e-3;
  d.settle_max_time_s = 0.5;
  d.transient_periods = 0;
  RunOptions o;
  const fs::path dir = fs::temp_directory_path() / ("vibcon_heap_slice_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  o.output_dir = dir.string();
  o.duration_s = 1e-3;
  o.checkpoint_interval_s = 0.0;
  o.threads = 1;
  o.quiet = true;
  run_dem(s, d, o);
  std::ifstream in(dir / result_file);
  std::stringstream text;
  text << in.rdbuf();
  const auto result = nlohmann::json::parse(text.str());
  fs::remove_all(dir);
  CHECK(result["particles_final"].get<long>() == 300);
  CHECK(result["settle_kinetic_energy_ratio"].get<double>() < d.settle_ke_ratio);
  const double angle = result["repose_angle_deg"].get<double>();
  INFO("ridge angle of repose " << angle << " deg");
  // The ridge's flanks slope along x only, at an angle a frictional heap stands at.
  CHECK(angle > 12.0);
  CHECK(angle < 40.0);
}

TEST_CASE("a slice that cannot work is refused, naming slice_width_mm") {
  const Scenario s = paper_scenario();
  auto refused = [&](const DemSettings& d) {
    try {
      validate(d, s);
    } catch (const InputError& e) {
      return std::string(e.what()).find("slice_width_mm") != std::string::npos;
    }
    return false;
  };
  CHECK_NOTHROW(validate(slice_settings(0.5e-3), s));
  CHECK(refused(slice_settings(0.2e-3)));   // under 3 neighbour cutoffs of a 0.1 mm sphere
  CHECK(refused(slice_settings(12e-3)));    // wider than the 10 mm trough
  DemSettings periodic = slice_settings(0.5e-3);
  periodic.periodic = true;
  CHECK(refused(periodic));
}
