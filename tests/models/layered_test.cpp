// The layered-slip model: its analytic limits (one layer equals the single body on a smooth
// floor, and on the fins when its bottom layer is the fin body; rigid chains move the bed as one
// block; the ratchet's onset equals the single body's oracle; intact chains hold to the sliding
// block's static limit), the paper's qualitative facts, monotonic trends, event accuracy and bad
// input.
#include <catch2/catch.hpp>

#include <cmath>
#include <utility>

#include "core/input_error.hpp"
#include "core/units.hpp"
#include "models/layered.hpp"
#include "models/registry.hpp"
#include "models/single_body.hpp"

using namespace vibcon;

namespace {

Prediction layered(const Scenario& s, const ParameterValues& p = {}, PredictOptions o = {}) {
  return find_model("layered").predict(s, p, o);
}

Scenario at(double amplitude_mm, double frequency_hz) {
  Scenario s = paper_scenario();
  s.drive = Drive(amplitude_mm * 1e-3, frequency_hz);
  return s;
}

double layer_vc(const Prediction& p, int k) {
  return p.extra.at("layer" + std::to_string(k) + "_vc_mm_s");
}

}  // namespace

TEST_CASE("one layer on a smooth floor equals the single body within 1%") {
  Scenario s = at(0.2, 70.0);
  s.trough.fins = FinProfile::smooth();
  const Prediction one = layered(s, {{"layers", 1.0}});
  const Prediction body = simulate_single_body(s, {s.material.friction_pw, 0.0}, {});
  REQUIRE(std::abs(body.conveying_velocity_m_s) > 1e-3);
  CHECK(one.conveying_velocity_m_s == Approx(body.conveying_velocity_m_s).epsilon(0.01));
}

TEST_CASE("one layer on the fins starts up the gentle face at the single body's oracle") {
  // g sin(beta + theta + phi) / cos(beta + phi): the rigid ratchet's forward limit.
  const Scenario s = paper_scenario();
  const double phi = std::atan(s.material.friction_pw), beta = std::atan(0.5);
  const double onset = s.gravity() * std::sin(beta + s.trough.incline_rad + phi) / std::cos(beta + phi);
  const double f = 40.0, w = 2 * units::pi * f;
  const Prediction below = layered(at(0.99 * onset / (w * w) * 1e3, f), {{"layers", 1.0}});
  const Prediction above = layered(at(1.02 * onset / (w * w) * 1e3, f), {{"layers", 1.0}});
  CHECK(below.stick_fraction == Approx(1.0).margin(1e-9));
  CHECK(below.conveying_velocity_m_s == 0.0);
  CHECK(above.stick_fraction < 0.999);
  CHECK(above.conveying_velocity_m_s > 0.0);
}

TEST_CASE("infinitely strong chains move the bed as one block") {
  const Scenario s = paper_scenario();
  const Prediction block =
      layered(s, {{"bulk_friction", 50.0}, {"chain_shear_modulus", 4e5}, {"chain_damping_ratio", 1.0}});
  const Prediction one = layered(s, {{"layers", 1.0}});
  REQUIRE(one.conveying_velocity_m_s > 1e-3);
  for (int k = 1; k <= 3; ++k) CHECK(layer_vc(block, k) * 1e-3 == Approx(one.conveying_velocity_m_s).epsilon(0.01));
  CHECK(std::abs(block.extra.at("layer3_lag_deg")) < 1.0);
  // whereas the default, soft chains let the top slip behind.
  CHECK(layer_vc(layered(s), 3) < 0.9 * layer_vc(layered(s), 1));
}

TEST_CASE("paper facts: State 1 at low Gamma, upper layers slower and lagging, smooth floor State 2") {
  CHECK(layered(at(0.2, 25.0)).state == FlowState::Stationary);  // Gamma 0.50
  CHECK(layered(at(0.02, 40.0)).state == FlowState::Stationary);
  const Prediction p = layered(paper_scenario());  // A = 0.4 mm, f = 40 Hz: State 3 in the DEM
  CHECK(p.state == FlowState::Conveyed);
  CHECK(layer_vc(p, 1) > layer_vc(p, 2));
  CHECK(layer_vc(p, 2) > layer_vc(p, 3));
  CHECK(p.extra.at("layer2_lag_deg") > 1.0);
  CHECK(p.extra.at("layer3_lag_deg") > p.extra.at("layer2_lag_deg"));
  CHECK(p.extra.at("layer3_vp_amplitude_mm_s") < p.extra.at("layer1_vp_amplitude_mm_s"));
  Scenario smooth = at(0.2, 70.0);
  smooth.trough.fins = FinProfile::smooth();
  CHECK(layered(smooth).state == FlowState::DownToBottom);
}

TEST_CASE("v_c falls as the bed grows deeper and as theta grows") {
  Scenario s = paper_scenario();
  double last = 1e9;
  for (double depth_mm : {0.4, 0.7, 1.4, 2.8}) {
    s.bed.depth_m = depth_mm * 1e-3;
    const double v = layered(s).conveying_velocity_m_s;
    INFO("depth " << depth_mm << " mm: v_c = " << v);
    CHECK(v < last);
    last = v;
  }
  s = paper_scenario();
  last = 1e9;
  for (double theta_deg : {1.0, 3.0, 5.0, 7.0, 9.0}) {
    s.trough.incline_rad = theta_deg * units::deg;
    const double v = layered(s).conveying_velocity_m_s;
    INFO("theta " << theta_deg << " deg: v_c = " << v);
    CHECK(v < last);
    last = v;
  }
}

TEST_CASE("intact chains hold the layers at rest up to the static limit of a block on the slope") {
  // A layer at rest on the slope, shaken along it at Gamma g, holds while the largest force it
  // needs, m g (Gamma + sin theta), stays inside the static cone mu_s m g cos theta (the sliding
  // block's threshold). At Gamma 0.5 on 5 deg that is mu_s above 0.59: 0.65 (tan 33 deg, the
  // sand's friction angle) holds every layer, 0.48 does not, nor does a static friction equal to
  // the sliding 0.24.
  const Scenario s = at(0.2, 25.0);
  const double gamma = 0.2e-3 * std::pow(2.0 * units::pi * 25.0, 2) / s.gravity();
  const double theta = s.trough.incline_rad;
  const double needed = (gamma + std::sin(theta)) / std::cos(theta);
  REQUIRE(needed == Approx(0.593).margin(0.002));
  auto run = [&](double ratio) {
    return layered(s, {{"bulk_friction", 0.24}, {"bulk_static_ratio", ratio}});
  };
  const Prediction held = run(0.65 / 0.24);
  for (int k = 1; k <= 3; ++k) CHECK(std::abs(layer_vc(held, k)) < 1e-6);
  CHECK(held.state == FlowState::Stationary);
  const Prediction weak = run(0.48 / 0.24);
  CHECK(layer_vc(weak, 3) < -0.05);
  // Past the threshold a larger static limit does not mean less creep: each break releases the
  // difference to the sliding friction, so a stick-slip cycle can move further.
  CHECK(layer_vc(run(1.0), 3) < -0.05);
  // The static limit is never below the sliding one.
  CHECK_THROWS_AS(run(0.9), InputError);
}

TEST_CASE("the floor drag slows the slip of the ratchet monotonically and leaves a bed at rest alone") {
  const Scenario s = at(0.4, 70.0);
  double last = 1e9, free_slip = 0.0;
  for (double drag : {0.0, 1.0, 10.0, 100.0, 300.0}) {  // in sqrt(g / d) = 313 /s
    const double v = layer_vc(layered(s, {{"floor_drag", drag}}), 1);
    INFO("floor drag " << drag << " sqrt(g/d): bottom layer " << v << " mm/s");
    CHECK(v < last);
    if (drag == 0.0) free_slip = v;
    last = v;
  }
  CHECK(free_slip > 5.0);
  CHECK(last < 0.1 * free_slip);  // drag >> omega: the bottom layer barely slips
  // Below the ratchet's onset the floor never slides, so the drag changes nothing.
  const Scenario still = at(0.02, 40.0);
  CHECK(layered(still, {{"floor_drag", 10.0}}).conveying_velocity_m_s ==
        layered(still).conveying_velocity_m_s);
}

TEST_CASE("layered: halving the tolerances changes v_c by less than 1%") {
  PredictOptions fine;
  fine.relative_tolerance *= 0.5;
  fine.absolute_tolerance_scale *= 0.5;
  for (const Scenario& s : {paper_scenario(), at(0.6, 50.0)}) {
    const double v = layered(s).conveying_velocity_m_s;
    REQUIRE(std::abs(v) > 1e-4);
    CHECK(layered(s, {}, fine).conveying_velocity_m_s == Approx(v).epsilon(0.01));
  }
}

TEST_CASE("layered: bad parameters are InputErrors") {
  const Scenario s = paper_scenario();
  CHECK_THROWS_AS(layered(s, {{"layers", -1.0}}), InputError);
  CHECK_THROWS_AS(layered(s, {{"layers", 0.0}}), InputError);
  CHECK_THROWS_AS(layered(s, {{"layers", 2.5}}), InputError);
  CHECK_THROWS_AS(layered(s, {{"chain_damping_ratio", 0.0}}), InputError);
  CHECK_THROWS_AS(layered(s, {{"bulk_friction", -0.2}}), InputError);
  CHECK_THROWS_AS(layered(s, {{"fin_body", 0.5}}), InputError);
  CHECK_THROWS_AS(layered(s, {{"fin_body", 2.0}}), InputError);
  CHECK_THROWS_AS(layered(s, {{"floor_drag", -1.0}}), InputError);
  // The dimensional names of before are refused, not ignored or misread.
  CHECK_THROWS_AS(layered(s, {{"floor_drag_hz", 300.0}}), InputError);
  CHECK_THROWS_AS(layered(s, {{"shear_modulus_pa", 200.0}}), InputError);
  CHECK_THROWS_AS(layered(s, {{"film_fluidity", -1.0}}), InputError);
  CHECK_THROWS_AS(layered(s, {{"film_span_lift", 0.0}}), InputError);
}

TEST_CASE("one layer as the fin body equals the single body on the fins within 1%") {
  // Periodic orbits (forward and backward ratchets at several drives): the same orbit.
  for (const auto& [a_mm, f_hz] : {std::pair{1.1, 30.0}, {0.9, 50.0}, {0.7, 50.0}, {0.8, 70.0}, {1.9, 20.0}}) {
    const Scenario s = at(a_mm, f_hz);
    const Prediction one = layered(s, {{"layers", 1.0}, {"fin_body", 1.0}});
    const Prediction body = simulate_single_body(s, {s.material.friction_pw, 0.0}, {});
    INFO("A " << a_mm << " mm, f " << f_hz << " Hz: " << one.conveying_velocity_m_s << " vs "
              << body.conveying_velocity_m_s);
    REQUIRE(body.steady_period_multiple > 0);
    REQUIRE(std::abs(body.conveying_velocity_m_s) > 1e-3);
    CHECK(one.conveying_velocity_m_s == Approx(body.conveying_velocity_m_s).epsilon(0.01));
  }
  // Chaotic bouncing (no periodic orbit): two long-run means of the same motion.
  for (double a_mm : {1.5, 2.0}) {
    const Scenario s = at(a_mm, 30.0);
    const Prediction one = layered(s, {{"layers", 1.0}, {"fin_body", 1.0}});
    const Prediction body = simulate_single_body(s, {s.material.friction_pw, 0.0}, {});
    INFO("A " << a_mm << " mm: " << one.conveying_velocity_m_s << " +- " << one.standard_error_m_s
              << " vs " << body.conveying_velocity_m_s << " +- " << body.standard_error_m_s);
    REQUIRE(body.steady_period_multiple == 0);
    REQUIRE(body.standard_error_m_s > 0.0);
    CHECK(std::abs(one.conveying_velocity_m_s - body.conveying_velocity_m_s) <=
          3.0 * std::hypot(one.standard_error_m_s, body.standard_error_m_s));
  }
}

TEST_CASE("the fin body carries the weight of the layers above it") {
  // Rigid chains on a smooth floor: the three layers slide as one block whose friction is that
  // of the whole bed's weight, i.e. as the single body. Were the upper layers' weight left off
  // the bottom layer, its friction would hold a third of the block's inertia and it would slide
  // much further.
  for (double a_mm : {0.2, 0.5}) {
    Scenario s = at(a_mm, 70.0);
    s.trough.fins = FinProfile::smooth();
    const Prediction block = layered(s, {{"fin_body", 1.0}, {"bulk_friction", 50.0},
                                         {"chain_shear_modulus", 4e4}, {"chain_damping_ratio", 1.0}});
    const Prediction body = simulate_single_body(s, {s.material.friction_pw, 0.0}, {});
    REQUIRE(std::abs(body.conveying_velocity_m_s) > 1e-3);
    CHECK(block.conveying_velocity_m_s == Approx(body.conveying_velocity_m_s).epsilon(0.01));
  }
}
