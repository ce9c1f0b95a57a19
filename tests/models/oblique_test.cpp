// The oblique-vibration model against the classical results of vibratory conveying and, in
// direction, the paper's frequency facts at A = 0.6 mm, theta = 5 deg.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>

#include "core/input_error.hpp"
#include "core/units.hpp"
#include "models/oblique.hpp"
#include "models/registry.hpp"
#include "models/single_body.hpp"

using namespace vibcon;

namespace {

// A smooth level floor driven at 20 Hz, 1 mm (Gamma 1.61), with the first mode placed far
// below the drive (1 Hz) so that Z / X = c rho^2 / (1 - rho^2) ~ -c: coupling -r gives Z in
// phase with X at ratio r, +r gives it in anti-phase.
Scenario level_smooth() {
  Scenario s = paper_scenario();
  s.trough.fins = FinProfile::smooth();
  s.trough.incline_rad = 0.0;
  s.drive = Drive(1e-3, 20.0);
  return s;
}

ParameterValues far_mode(double coupling) {
  return {{"first_frequency_hz", 1.0}, {"first_damping_ratio", 1e-3}, {"coupling", coupling}};
}

Prediction oblique(const Scenario& s, const ParameterValues& p, PredictOptions o = {}) {
  return find_model("oblique").predict(s, p, o);
}

bool ever_flies(const Prediction& p) {
  // Column "mode" of the single body's trajectory: 0 is flight.
  return std::any_of(p.trajectory.rows.begin(), p.trajectory.rows.end(),
                     [](const std::vector<double>& r) { return r.back() == 0.0; });
}

}  // namespace

TEST_CASE("no throw while A r omega^2 < g cos theta, throw above it") {
  PredictOptions o;
  o.record_trajectory = true;
  o.samples_per_period = 400;
  const Scenario s = level_smooth();
  const Prediction below = oblique(s, far_mode(-0.5), o);
  CHECK(below.extra.at("throw_number") == Approx(0.5 * 1e-3 * std::pow(2 * units::pi * 20, 2) / 9.8).epsilon(0.01));
  REQUIRE(below.extra.at("throw_number") < 1.0);
  CHECK_FALSE(ever_flies(below));
  const Prediction above = oblique(s, far_mode(-0.8), o);
  REQUIRE(above.extra.at("throw_number") > 1.0);
  CHECK(ever_flies(above));
}

TEST_CASE("level smooth floor: Z in phase with X conveys +x, anti-phase -x, mirror images") {
  const Scenario s = level_smooth();
  const Prediction in_phase = oblique(s, far_mode(-0.5));
  const Prediction anti = oblique(s, far_mode(0.5));
  CHECK(std::abs(in_phase.extra.at("normal_phase_deg")) < 1.0);
  CHECK(std::abs(anti.extra.at("normal_phase_deg")) > 179.0);
  CHECK(in_phase.conveying_velocity_m_s > 1e-3);
  CHECK(anti.conveying_velocity_m_s < -1e-3);
  // On a level floor the two motions are mirror images of each other.
  CHECK(in_phase.conveying_velocity_m_s == Approx(-anti.conveying_velocity_m_s).epsilon(0.01));
}

TEST_CASE("Z = 0 reduces to the longitudinal single body") {
  Scenario s = paper_scenario();
  s.drive = Drive(0.6e-3, 55.0);
  const Prediction flat = oblique(s, {{"coupling", 0.0}});
  CHECK(flat.extra.at("normal_ratio") == 0.0);
  const Prediction body = simulate_single_body(s, {0.5 * s.material.friction_pw, 0.0}, {});
  CHECK(flat.conveying_velocity_m_s == Approx(body.conveying_velocity_m_s).epsilon(1e-9));
  CHECK(std::abs(flat.conveying_velocity_m_s) > 1e-3);
  // and the modal motion does change it.
  CHECK(oblique(s, {}).extra.at("normal_ratio") > 0.0);
}

TEST_CASE("the paper's frequency facts at A = 0.6 mm, theta = 5 deg, in direction") {
  Scenario s = paper_scenario();
  PredictOptions o;
  o.max_periods = 200;
  for (double f : {10.0, 20.0, 25.0}) {
    s.drive = Drive(0.6e-3, f);
    INFO("f = " << f);
    CHECK(oblique(s, {}, o).state == FlowState::Stationary);
  }
  s.drive = Drive(0.6e-3, 55.0);
  CHECK(oblique(s, {}, o).state == FlowState::Conveyed);
  s.drive = Drive(0.6e-3, 65.0);
  CHECK(oblique(s, {}, o).state == FlowState::DownToBottom);
  s.drive = Drive(0.6e-3, 70.0);
  CHECK(oblique(s, {}, o).state == FlowState::Conveyed);
}

TEST_CASE("oblique: halving the tolerances changes v_c by less than 1%") {
  Scenario s = paper_scenario();
  s.drive = Drive(0.6e-3, 55.0);
  PredictOptions fine;
  fine.relative_tolerance *= 0.5;
  fine.absolute_tolerance_scale *= 0.5;
  const double v = oblique(s, {}).conveying_velocity_m_s;
  REQUIRE(std::abs(v) > 1e-3);
  CHECK(oblique(s, {}, fine).conveying_velocity_m_s == Approx(v).epsilon(0.01));
}

TEST_CASE("oblique: bad modal parameters are InputErrors") {
  const Scenario s = paper_scenario();
  CHECK_THROWS_AS(oblique(s, {{"first_damping_ratio", 0.0}}), InputError);
  CHECK_THROWS_AS(oblique(s, {{"first_frequency_hz", 0.0}}), InputError);
  CHECK_THROWS_AS(oblique(s, {{"first_frequency_hz", -63.0}}), InputError);
}
