// The layered model's fluidised film (models/film_flow): the fin lift, the Nusselt oracle of a
// film over the whole bed, its limits (no film, a film vanishing at its onset), the mirror symmetry of the
// slope, its scalings with depth, slope and fluidity, and the model's use of it.
#include <catch2/catch.hpp>

#include <cmath>
#include <numeric>

#include "core/input_error.hpp"
#include "core/metrics.hpp"
#include "core/units.hpp"
#include "models/film_flow.hpp"
#include "models/registry.hpp"

using namespace vibcon;

namespace {

Scenario drive(double amplitude_mm, double frequency_hz, double incline_deg = 5.0) {
  Scenario s = paper_scenario();
  s.drive = Drive(amplitude_mm * 1e-3, frequency_hz);
  s.trough.incline_rad = units::deg_to_rad(incline_deg);
  return s;
}

// Fully fluid at a fin lift >= 1 (onset 0, span 1).
const FilmFlowLaw whole_bed{2.0, 0.0, 1.0};
const std::vector<double> chains{4e-3, 3e-3, 2e-3};

// nu = d A omega (tan beta + 1 / tan alpha) / 2 / fluidity, by hand.
double nu(const Scenario& s, const FilmFlowLaw& law) {
  const double ratio = 0.5 * (s.trough.fins.tan_beta() + 1.0 / s.trough.fins.tan_alpha());
  return s.bed.particle_diameter_m * s.drive.amplitude_m() * s.drive.omega() * ratio / law.fluidity;
}

}  // namespace

TEST_CASE("film over the whole bed: the Nusselt film mean and layer means, no conveying left") {
  const Scenario s = drive(0.4, 40.0);
  const double h = 0.6e-3, t = h / 3.0;
  const FilmFlow f = film_flow(s, h, chains, whole_bed);
  REQUIRE(f.fluid_fraction == 1.0);
  CHECK(f.base_velocity_m_s == 0.0);  // the film's base is the fins: the ratchet is gone
  const double a = -s.gravity() * std::sin(s.trough.incline_rad), v = nu(s, whole_bed);
  CHECK(f.viscosity_m2_s == Approx(v).epsilon(1e-12));
  // Depth-averaged Nusselt film: a h^2 / (3 nu), whatever the chains did.
  CHECK(f.bed_mean_m_s == Approx(a * h * h / (3.0 * v)).epsilon(1e-12));
  // Layer k's mean from the profile u(z) = (a / nu)(h z - z^2 / 2), integrated by hand.
  auto U = [&](double z) { return h * z * z / 2.0 - z * z * z / 6.0; };
  for (int k = 0; k < 3; ++k)
    CHECK(f.layer_mean_m_s[k] == Approx(a / v * (U((k + 1) * t) - U(k * t)) / t).epsilon(1e-12));
  CHECK(f.layer_mean_m_s[2] < f.layer_mean_m_s[1]);  // the surface flows fastest down the slope
  CHECK(f.layer_mean_m_s[1] < f.layer_mean_m_s[0]);
  CHECK(f.layer_mean_m_s[0] < 0.0);
}

TEST_CASE("the fin lift: steep-face push and gentle-face slide averaged, nothing on a smooth floor") {
  Scenario s = drive(0.4, 40.0);
  const double gamma = vibration_strength(s);
  CHECK(fin_lift(s) == Approx(gamma * 0.5 * (0.5 + 1.0 / 2.0)));
  s.trough.fins = FinProfile::sawtooth(3.0, 0.35, 0.4e-3);
  CHECK(fin_lift(s) == Approx(gamma * 0.5 * (0.35 + 1.0 / 3.0)));
  s.trough.fins = FinProfile::smooth();
  CHECK(fin_lift(s) == 0.0);
  const FilmFlow f = film_flow(s, 0.6e-3, chains, whole_bed);
  CHECK(f.fluid_fraction == 0.0);
  CHECK(f.layer_mean_m_s == chains);
}

TEST_CASE("no film: fluidity 0 or a lift below the onset leaves the chain velocities") {
  const Scenario s = drive(0.4, 40.0);  // Gamma 2.58, lift 1.29
  for (const FilmFlowLaw law : {FilmFlowLaw{0.0, 0.0, 1.0}, FilmFlowLaw{2.0, 1.3, 1.0}}) {
    const FilmFlow f = film_flow(s, 0.6e-3, chains, law);
    CHECK(f.fluid_fraction == 0.0);
    CHECK(f.layer_mean_m_s == chains);
    CHECK(f.bed_mean_m_s == Approx(3e-3).epsilon(1e-14));
  }
}

TEST_CASE("the film grows continuously from its onset: a thin film barely changes the bed") {
  const Scenario s = drive(0.4, 40.0);
  const double lift = fin_lift(s);
  const FilmFlowLaw thin{2.0, lift - 1e-6, 1.0};  // fluid fraction 1e-6
  const FilmFlow f = film_flow(s, 0.6e-3, chains, thin);
  REQUIRE(f.fluid_fraction == Approx(1e-6).epsilon(1e-6));
  CHECK(f.base_velocity_m_s == Approx(chains.back()).epsilon(1e-12));
  CHECK(f.bed_mean_m_s == Approx(3e-3).epsilon(1e-9));
  // Half the bed: the bottom layer stays dense and keeps its chain velocity.
  const FilmFlow half = film_flow(s, 0.6e-3, chains, {2.0, lift - 0.5, 1.0});
  CHECK(half.fluid_fraction == Approx(0.5));
  CHECK(half.layer_mean_m_s[0] == chains[0]);
  CHECK(half.base_velocity_m_s == Approx(3e-3).epsilon(1e-12));  // the middle layer's centre
}

TEST_CASE("film symmetry and scalings: mirrored slope, level trough, depth squared, fluidity") {
  const std::vector<double> still(3, 0.0);
  const double up = film_flow(drive(0.4, 40.0, 5.0), 0.6e-3, still, whole_bed).bed_mean_m_s;
  const double down = film_flow(drive(0.4, 40.0, -5.0), 0.6e-3, still, whole_bed).bed_mean_m_s;
  CHECK(up < 0.0);
  CHECK(down == Approx(-up).epsilon(1e-12));
  // A fully fluid bed on a level trough is not conveyed at all, whatever the chains did.
  CHECK(film_flow(drive(0.4, 40.0, 0.0), 0.6e-3, chains, whole_bed).bed_mean_m_s == 0.0);
  const double deeper = film_flow(drive(0.4, 40.0, 5.0), 1.2e-3, still, whole_bed).bed_mean_m_s;
  CHECK(deeper == Approx(4.0 * up).epsilon(1e-12));
  const FilmFlowLaw twice{4.0, 0.0, 1.0};
  CHECK(film_flow(drive(0.4, 40.0, 5.0), 0.6e-3, still, twice).bed_mean_m_s ==
        Approx(2.0 * up).epsilon(1e-12));
}

TEST_CASE("film on a point-mass bed is an InputError") {
  Scenario s = drive(0.4, 40.0);
  s.bed.particle_diameter_m = 0.0;
  CHECK_THROWS_AS(film_flow(s, 0.6e-3, chains, whole_bed), InputError);
  CHECK_NOTHROW(film_flow(s, 0.6e-3, chains, FilmFlowLaw{}));  // no film: no grain scale needed
}

TEST_CASE("layered model with a film over the whole bed predicts the Nusselt film") {
  const Scenario s = drive(0.4, 60.0);
  const ParameterValues film{{"film_fluidity", 2.0}, {"film_onset_lift", 0.0}, {"film_span_lift", 1.0}};
  PredictOptions o;
  o.record_trajectory = true;
  const Prediction p = find_model("layered").predict(s, film, o);
  const double h = s.bed.effective_depth_m(s.trough), v = nu(s, whole_bed);
  const double a = -s.gravity() * std::sin(s.trough.incline_rad);
  CHECK(p.conveying_velocity_m_s == Approx(a * h * h / (3.0 * v)).epsilon(1e-9));
  CHECK(p.state == classify_flow(p.conveying_velocity_m_s));
  CHECK(p.extra.at("film_fraction") == 1.0);
  double mean = 0.0;
  for (int k = 1; k <= 3; ++k) mean += p.extra.at("layer" + std::to_string(k) + "_vc_mm_s") / 3.0;
  CHECK(mean == Approx(p.conveying_velocity_m_s * 1e3).epsilon(1e-9));
  // Without the film the chains convey this bed uphill.
  CHECK(find_model("layered").predict(s, {}, {}).conveying_velocity_m_s > 1e-3);
}
