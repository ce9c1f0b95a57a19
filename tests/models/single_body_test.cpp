// The single body on the sawtooth against analytic oracles, symmetry and limits:
// - slip onset from rest in a valley: A w^2 = g sin(beta + theta + phi) / cos(beta + phi);
// - self-locking steep face (mu tan alpha > 1): the body never climbs it;
// - smooth floor: v_c = 0 when level, <= 0 when inclined, State 1 below the slip threshold;
// - v_c non-decreasing in A above the conveying onset; results insensitive to tolerances.
#include <catch2/catch.hpp>

#include <cmath>

#include "models/contact_path.hpp"
#include "models/single_body.hpp"
#include "test_support.hpp"

using namespace vibcon;
using Catch::Matchers::WithinRel;

namespace {

const SingleBodyModel model;

Scenario with_fins(double tan_alpha, double tan_beta, double incline_deg, double mu) {
  Scenario s = paper_scenario();
  s.trough.fins = FinProfile::sawtooth(tan_alpha, tan_beta, 0.4e-3);
  s.trough.incline_rad = units::deg_to_rad(incline_deg);
  s.material.friction_pw = mu;
  return s;
}

bool moves_at(Scenario s, double amplitude_m) {
  s.drive = Drive(amplitude_m, s.drive.frequency_hz());
  PredictOptions o;
  o.min_periods = o.max_periods = 1;  // the first period, which starts at rest in the valley
  return model.predict(s, {}, o).stick_fraction < 1.0 - 1e-9;
}

// Smallest amplitude that makes the body slip at all, by bisection.
double onset_amplitude(const Scenario& s, double guess) {
  double lo = 0.5 * guess, hi = 2.0 * guess;
  REQUIRE_FALSE(moves_at(s, lo));
  REQUIRE(moves_at(s, hi));
  for (int i = 0; i < 40; ++i) {
    const double mid = 0.5 * (lo + hi);
    (moves_at(s, mid) ? hi : lo) = mid;
  }
  return 0.5 * (lo + hi);
}

}  // namespace

TEST_CASE("slip onset from rest in a valley matches the analytic threshold") {
  struct Case { double tan_beta, theta_deg, mu, diameter_mm; };
  const Case cases[] = {{0.5, 5.0, 0.6, 0.0}, {0.5, 5.0, 0.6, 0.1}, {0.3, 0.0, 0.4, 0.0},
                        {0.5, 10.0, 0.3, 0.1}, {0.8, -5.0, 0.5, 0.0}, {0.25, 20.0, 0.7, 0.05}};
  for (const Case& c : cases) {
    Scenario s = with_fins(2.0, c.tan_beta, c.theta_deg, c.mu);
    s.bed.particle_diameter_m = s.bed.diameter_min_m = s.bed.diameter_max_m = c.diameter_mm * 1e-3;
    const double beta = std::atan(c.tan_beta), theta = units::deg_to_rad(c.theta_deg);
    const double phi = std::atan(c.mu);
    const double a_c = s.gravity() * std::sin(beta + theta + phi) / std::cos(beta + phi);
    const double w = s.drive.omega();
    INFO("tan beta " << c.tan_beta << ", theta " << c.theta_deg << ", mu " << c.mu << ", d "
                     << c.diameter_mm);
    CHECK_THAT(onset_amplitude(s, a_c / (w * w)) * w * w, WithinRel(a_c, 0.01));
  }
}

TEST_CASE("a self-locking steep face is never climbed but a non-locking one is") {
  // Fastest slide up (toward -x) along a steep face seen over drives up to Gamma = 6: with
  // mu tan(alpha) > 1 friction always wins there, whatever the drive does.
  auto fastest_climb = [](const Scenario& base) {
    const ContactPath path(base.trough.fins, 0.5 * base.bed.particle_diameter_m);
    double worst = 0.0;
    for (double gamma : {1.0, 1.7, 2.0, 2.5, 3.0, 4.0, 6.0}) {
      Scenario s = base;
      s.drive = Drive(test::amplitude_for_gamma(gamma, 40.0), 40.0);
      PredictOptions o;
      o.record_trajectory = true;
      o.trajectory_periods = 20;
      o.max_periods = 60;
      for (const auto& row : model.predict(s, {}, o).trajectory.rows) {
        const double x = row[3] * 1e-3, z = row[4] * 1e-3, vx = row[5] * 1e-3;
        const auto steep = path.segment(base.trough.fins.period_index(x), PathPiece::SteepLine);
        const bool sliding_on_steep = row[7] == 1.0 && x > steep.x_begin && x < steep.x_end &&
                                      std::abs(z - path.height(x)) < 1e-9;
        if (sliding_on_steep) worst = std::max(worst, -vx);
      }
    }
    return worst;
  };
  CHECK(fastest_climb(with_fins(2.0, 0.5, 5.0, 0.6)) == 0.0);  // mu tan(alpha) = 1.2
  CHECK(fastest_climb(with_fins(1.2, 0.5, 5.0, 0.3)) > 1e-3);  // mu tan(alpha) = 0.36
}

TEST_CASE("smooth floor: no drift when level and none uphill when inclined and State 1 below slip") {
  PredictOptions o;
  for (double a_mm : {0.1, 0.4, 0.8}) {
    for (double f : {20.0, 40.0, 70.0}) {
      Scenario s = test::at(a_mm, f, 0.0);
      s.trough.fins = FinProfile::smooth();
      INFO("A " << a_mm << " mm, f " << f << " Hz");
      const auto level = model.predict(s, {}, o);
      CHECK(std::abs(level.conveying_velocity_m_s) < 1e-4 * s.drive.amplitude_m() * s.drive.omega());
      s.trough.incline_rad = units::deg_to_rad(5.0);
      CHECK(model.predict(s, {}, o).conveying_velocity_m_s <= 1e-9);
    }
  }
  // Below the backward-slip threshold g (mu cos theta - sin theta) the body never moves.
  Scenario s = test::at(0.1, 40.0, 5.0);
  s.trough.fins = FinProfile::smooth();
  const double g = s.gravity(), th = s.trough.incline_rad, mu = s.material.friction_pw;
  const double a_slip = g * (mu * std::cos(th) - std::sin(th));
  s.drive = Drive(0.98 * a_slip / (s.drive.omega() * s.drive.omega()), 40.0);
  const auto below = model.predict(s, {}, o);
  CHECK(below.state == FlowState::Stationary);
  CHECK_THAT(below.stick_fraction, Catch::Matchers::WithinAbs(1.0, 1e-9));
  s.drive = Drive(1.02 * a_slip / (s.drive.omega() * s.drive.omega()), 40.0);
  CHECK(model.predict(s, {}, o).stick_fraction < 1.0);
}

TEST_CASE("v_c does not decrease with amplitude above the conveying onset") {
  // At 30 Hz the body conveys from A = 1.1 mm on, on periodic orbits; each point's error bar
  // (zero for a periodic orbit) is allowed for.
  PredictOptions o;
  o.max_periods = 600;
  double prev_v = -1.0, prev_se = 0.0;
  for (double a_mm = 1.1; a_mm <= 2.0 + 1e-9; a_mm += 0.1) {
    const auto p = model.predict(test::at(a_mm, 30.0), {}, o);
    INFO("A = " << a_mm << " mm: v_c = " << p.conveying_velocity_m_s * 1e3 << " mm/s");
    CHECK(p.state == FlowState::Conveyed);
    CHECK(p.conveying_velocity_m_s >= prev_v - 2.0 * (prev_se + p.standard_error_m_s));
    prev_v = p.conveying_velocity_m_s;
    prev_se = p.standard_error_m_s;
  }
}

TEST_CASE("halving the tolerances changes v_c by less than 1%") {
  // Periodic orbits (forward and backward ratchets) at several drives.
  struct Point { double a_mm, f_hz; };
  for (const Point pt : {Point{1.1, 30.0}, Point{0.9, 50.0}, Point{0.7, 50.0}, Point{0.8, 70.0},
                         Point{1.9, 20.0}}) {
    PredictOptions o;
    const auto base = model.predict(test::at(pt.a_mm, pt.f_hz), {}, o);
    o.relative_tolerance *= 0.5;
    o.absolute_tolerance_scale *= 0.5;
    const auto fine = model.predict(test::at(pt.a_mm, pt.f_hz), {}, o);
    INFO("A " << pt.a_mm << " mm, f " << pt.f_hz << " Hz: " << base.conveying_velocity_m_s
              << " vs " << fine.conveying_velocity_m_s);
    REQUIRE(base.steady_period_multiple > 0);
    REQUIRE(std::abs(base.conveying_velocity_m_s) > 1e-3);
    CHECK_THAT(fine.conveying_velocity_m_s, WithinRel(base.conveying_velocity_m_s, 0.01));
  }
}

TEST_CASE("without a periodic orbit tolerances move v_c only within its error bar") {
  for (double a_mm : {1.5, 1.7, 2.0}) {
    PredictOptions o;
    o.max_periods = 800;
    const auto base = model.predict(test::at(a_mm, 30.0), {}, o);
    o.relative_tolerance *= 0.5;
    o.absolute_tolerance_scale *= 0.5;
    const auto fine = model.predict(test::at(a_mm, 30.0), {}, o);
    INFO("A " << a_mm << " mm: " << base.conveying_velocity_m_s << " +- " << base.standard_error_m_s
              << " vs " << fine.conveying_velocity_m_s << " +- " << fine.standard_error_m_s);
    REQUIRE(base.steady);
    CHECK(std::abs(fine.conveying_velocity_m_s - base.conveying_velocity_m_s) <=
          3.0 * std::hypot(base.standard_error_m_s, fine.standard_error_m_s));
  }
}

TEST_CASE("the paper's point is stationary for the lumped body and fast to predict") {
  const auto p = model.predict(test::at(0.4, 40.0), {}, PredictOptions{});
  CHECK(p.steady);
  CHECK(p.confined);
  CHECK(p.state == FlowState::Stationary);
  CHECK_THAT(p.vibration_strength, WithinRel(2.578, 0.001));
}
