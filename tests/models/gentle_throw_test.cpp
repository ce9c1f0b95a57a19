// The layered model's gentle-face throw (models/gentle_throw): its lift, its limits (off, below
// the onset, a smooth floor), the oracle of a fully thrown bed on a level trough (its drift
// linear in A omega and in the lift above the onset), the slope's pull during flight (odd in
// theta, the inelastic flight's fall), the linear blend in between and the model's use of it.
#include <catch2/catch.hpp>

#include <cmath>

#include "core/input_error.hpp"
#include "core/metrics.hpp"
#include "core/units.hpp"
#include "models/gentle_throw.hpp"
#include "models/inelastic_flight.hpp"
#include "models/registry.hpp"

using namespace vibcon;

namespace {

// Level by default, so that gravity pulls nothing along the trough during a flight.
Scenario drive(double amplitude_mm, double frequency_hz, double tan_beta = 0.5, double incline_deg = 0.0) {
  Scenario s = paper_scenario();
  s.trough.incline_rad = incline_deg * units::pi / 180.0;
  s.drive = Drive(amplitude_mm * 1e-3, frequency_hz);
  s.trough.fins = FinProfile::sawtooth(2.0, tan_beta, 0.4e-3);
  return s;
}

const std::vector<double> chains{4e-3, 3e-3, 2e-3};

// A omega, by hand.
double trough_speed(const Scenario& s) {
  return s.drive.amplitude_m() * 2.0 * units::pi * s.drive.frequency_hz();
}

}  // namespace

TEST_CASE("the gentle lift is Gamma tan(beta), and nothing on a smooth floor") {
  Scenario s = drive(0.5, 50.0, 0.6);
  CHECK(gentle_lift(s) == Approx(vibration_strength(s) * 0.6).epsilon(1e-12));
  s.trough.fins = FinProfile::smooth();
  CHECK(gentle_lift(s) == 0.0);
}

TEST_CASE("no throw: disabled, below the onset or on a smooth floor the means are kept") {
  const Scenario s = drive(0.5, 50.0);  // Gamma 5.0, lift 2.5
  auto unchanged = [&](const Scenario& sc, const GentleThrowLaw& law) {
    const GentleThrow t = gentle_throw(sc, chains, law);
    CHECK(t.thrown_fraction == 0.0);
    CHECK(t.layer_mean_m_s == chains);
    CHECK(t.bed_mean_m_s == Approx(3e-3).epsilon(1e-12));
  };
  unchanged(s, GentleThrowLaw{false, 0.0, 1.0, 2.0});
  unchanged(s, GentleThrowLaw{true, 2.6, 1.0, 2.0});
  Scenario smooth = s;
  smooth.trough.fins = FinProfile::smooth();
  unchanged(smooth, GentleThrowLaw{true, 0.0, 1.0, 2.0});
}

TEST_CASE("a fully thrown bed drifts back at drift * A omega * (lift - onset), whatever the chains did") {
  const Scenario s = drive(0.5, 50.0);
  const GentleThrowLaw law{true, 1.0, 1.0, 0.3};  // lift ~2.5 is past onset + span
  const GentleThrow t = gentle_throw(s, chains, law);
  REQUIRE(t.thrown_fraction == 1.0);
  const double lift = gentle_lift(s);
  const double v = -0.3 * trough_speed(s) * (lift - 1.0);
  CHECK(t.drift_m_s == Approx(v).epsilon(1e-12));
  CHECK(t.bed_mean_m_s == Approx(v).epsilon(1e-12));
  for (double layer : t.layer_mean_m_s) CHECK(layer == Approx(v).epsilon(1e-12));
  // The same lift from another drive: the drift follows A omega, not Gamma alone.
  const Scenario slower = drive(0.5 * 4.0, 25.0);  // the same Gamma at half the frequency
  REQUIRE(vibration_strength(slower) == Approx(vibration_strength(s)));
  CHECK(gentle_throw(slower, chains, law).bed_mean_m_s == Approx(2.0 * v).epsilon(1e-12));
  // Past full throw the drift keeps growing with the flight: twice the lift above the onset,
  // twice the drift.
  const GentleThrowLaw earlier{true, lift - 2.0 * (lift - 1.0), 0.5, 0.3};
  REQUIRE(gentle_throw(s, chains, earlier).thrown_fraction == 1.0);
  CHECK(gentle_throw(s, chains, earlier).bed_mean_m_s == Approx(2.0 * v).epsilon(1e-12));
}

TEST_CASE("on a slope the thrown bed also falls downhill while it flies, by the inelastic flight") {
  const GentleThrowLaw law{true, 1.0, 1.0, 0.3};
  const Scenario level = drive(0.5, 50.0);
  const double lift = gentle_lift(level);
  const double level_drift = gentle_throw(level, chains, law).drift_m_s;
  const double factor = inelastic_flight(1.0 + (lift - law.onset_lift)).drift_factor;
  REQUIRE(factor > 0.0);
  for (double deg : {1.0, 5.0, 10.0}) {
    const Scenario s = drive(0.5, 50.0, 0.5, deg);
    const GentleThrow t = gentle_throw(s, chains, law);
    const double fall = -s.gravity() * std::sin(deg * units::pi / 180.0) / s.drive.omega() * factor;
    CHECK(t.gravity_drift_m_s == Approx(fall).epsilon(1e-12));
    CHECK(t.drift_m_s == Approx(level_drift + fall).epsilon(1e-12));
    // The same slope the other way pulls the flying bed forward as much.
    const GentleThrow mirrored = gentle_throw(drive(0.5, 50.0, 0.5, -deg), chains, law);
    CHECK(mirrored.gravity_drift_m_s == Approx(-fall).epsilon(1e-12));
    // Without the share the slope is not felt in flight.
    GentleThrowLaw blind = law;
    blind.gravity_share = 0.0;
    CHECK(gentle_throw(s, chains, blind).drift_m_s == Approx(level_drift).epsilon(1e-12));
  }
  CHECK(gentle_throw(level, chains, law).gravity_drift_m_s == 0.0);
}

TEST_CASE("the thrown fraction grows linearly from the onset and blends the two velocities") {
  const Scenario s = drive(0.4, 50.0);  // lift = Gamma / 2
  const double lift = gentle_lift(s);
  const GentleThrowLaw law{true, lift - 0.25, 1.0, 0.5};
  const GentleThrow t = gentle_throw(s, chains, law);
  CHECK(t.thrown_fraction == Approx(0.25).epsilon(1e-12));
  const double drift = -0.5 * trough_speed(s) * 0.25;
  for (int k = 0; k < 3; ++k)
    CHECK(t.layer_mean_m_s[k] == Approx(0.75 * chains[k] + 0.25 * drift).epsilon(1e-12));
  CHECK(t.bed_mean_m_s == Approx(0.75 * 3e-3 + 0.25 * drift).epsilon(1e-12));
  // A steeper gentle face at the same drive throws more of the bed.
  CHECK(gentle_throw(drive(0.4, 50.0, 0.6), chains, law).thrown_fraction > t.thrown_fraction);
}

TEST_CASE("a throw span that is not positive is an InputError") {
  CHECK_THROWS_AS(gentle_throw(drive(0.4, 50.0), chains, GentleThrowLaw{true, 1.0, 0.0, 0.5}),
                  InputError);
}

TEST_CASE("layered model with its bed fully thrown predicts the thrown drift") {
  const Scenario s = drive(0.5, 50.0);
  const ParameterValues thrown{{"gentle_throw", 1.0}, {"throw_onset_lift", 0.5},
                               {"throw_span_lift", 1.0}, {"throw_drift", 0.2}};
  PredictOptions o;
  o.record_trajectory = true;
  const Prediction p = find_model("layered").predict(s, thrown, o);
  const double v = -0.2 * trough_speed(s) * (gentle_lift(s) - 0.5);
  CHECK(p.conveying_velocity_m_s == Approx(v).epsilon(1e-9));
  CHECK(p.state == FlowState::DownToBottom);
  CHECK(p.extra.at("thrown_fraction") == 1.0);
  CHECK(p.period_spread_m_s == 0.0);  // nothing of the chains' period-to-period spread is left
  for (int k = 1; k <= 3; ++k)
    CHECK(p.extra.at("layer" + std::to_string(k) + "_vc_mm_s") == Approx(v * 1e3).epsilon(1e-9));
  // Off (the default) the chains convey this bed uphill.
  CHECK(find_model("layered").predict(s, {}, {}).conveying_velocity_m_s > 1e-3);
  CHECK_THROWS_AS(find_model("layered").predict(s, {{"gentle_throw", 0.5}}, {}), InputError);
}

TEST_CASE("layered model: a fully thrown bed conveys less the steeper the trough") {
  const ParameterValues thrown{{"gentle_throw", 1.0}, {"throw_onset_lift", 0.5},
                               {"throw_span_lift", 1.0}, {"throw_drift", 0.2}};
  double previous = 1.0;
  for (double deg : {1.0, 5.0, 10.0}) {
    const double v = find_model("layered").predict(drive(0.5, 50.0, 0.5, deg), thrown, {}).conveying_velocity_m_s;
    CHECK(v < previous);
    previous = v;
  }
}
