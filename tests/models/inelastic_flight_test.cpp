// The completely inelastic bed's flights (models/inelastic_flight): no flight at or below one g,
// the take-off phase, the analytic period-one orbit at Gamma_e = sqrt(1 + pi^2) (a flight of
// exactly one period), landings that really are the first contact, and past it the bed leaving
// again inside the take-off window, period doubling and flights of more than one period.
#include <catch2/catch.hpp>

#include <cmath>
#include <limits>

#include "core/input_error.hpp"
#include "core/units.hpp"
#include "models/inelastic_flight.hpp"

using namespace vibcon;

namespace {
// The bed's height above the floor, in g / omega^2, a phase s after leaving at phi0.
double gap(double gamma, double phi0, double s) {
  return gamma * std::sin(phi0) + gamma * std::cos(phi0) * s - 0.5 * s * s - gamma * std::sin(phi0 + s);
}
}  // namespace

TEST_CASE("a floor that never pulls away faster than g throws nothing") {
  for (double g : {0.0, 0.5, 1.0}) {
    const InelasticFlight f = inelastic_flight(g);
    CHECK(f.drift_factor == 0.0);
    CHECK(f.flights == 0);
  }
  CHECK_THROWS_AS(inelastic_flight(std::numeric_limits<double>::quiet_NaN()), InputError);
}

TEST_CASE("at Gamma_e = sqrt(1 + pi^2) the bed flies exactly one period") {
  // Leaving at sin(phi0) = 1 / Gamma_e with the floor's speed Gamma_e cos(phi0) = pi, the bed is
  // back on the floor one period later: the classic period-one orbit.
  const double gamma = std::sqrt(1.0 + units::pi * units::pi);
  const InelasticFlight f = inelastic_flight(gamma);
  CHECK(f.takeoff_phase_rad == Approx(std::asin(1.0 / gamma)).epsilon(1e-12));
  CHECK(f.mean_flight_rad == Approx(2.0 * units::pi).epsilon(1e-6));
  CHECK(f.mean_cycle_rad == Approx(2.0 * units::pi).epsilon(1e-6));
  CHECK(f.drift_factor == Approx(units::pi).epsilon(1e-6));  // (2 pi)^2 / 2 / (2 pi)
}

TEST_CASE("below sqrt(1 + pi^2) one flight a period, landing at the first contact, longer with Gamma_e") {
  double previous = 0.0;
  for (double gamma : {1.05, 1.5, 2.0, 2.5, 3.0, 3.25}) {
    const InelasticFlight f = inelastic_flight(gamma);
    const double phi0 = std::asin(1.0 / gamma);
    const double tau = f.mean_flight_rad;
    CHECK(f.flights == 1);
    CHECK(f.mean_cycle_rad == Approx(2.0 * units::pi).epsilon(1e-12));
    CHECK(tau > previous);
    CHECK(tau < 2.0 * units::pi);
    CHECK(f.drift_factor == Approx(0.5 * tau * tau / (2.0 * units::pi)).epsilon(1e-12));
    // The landing closes the gap, and the bed stays above the floor all the way there.
    CHECK(std::abs(gap(gamma, phi0, tau)) < 1e-9 * gamma);
    for (int i = 1; i < 1000; ++i) CHECK(gap(gamma, phi0, tau * i / 1000.0) > 0.0);
    previous = tau;
  }
}

TEST_CASE("beyond one period of flight: leaving again inside the window, whole-period cycles") {
  const double two_pi = 2.0 * units::pi;
  // Just past sqrt(1 + pi^2) the first flight lands inside the next take-off window and the bed
  // leaves again at once; it settles on a one-flight orbit, which must last whole periods: here
  // exactly one, so the drift factor is the one-period orbit's pi again.
  const InelasticFlight settled = inelastic_flight(3.5);
  CHECK(settled.flights == 1);
  CHECK(settled.mean_flight_rad == Approx(two_pi).epsilon(1e-6));
  CHECK(settled.mean_cycle_rad == Approx(two_pi).epsilon(1e-6));
  CHECK(settled.drift_factor == Approx(units::pi).epsilon(1e-6));
  // Further up, two flights share two periods (period doubling).
  for (double gamma : {4.0, 4.6}) {
    const InelasticFlight f = inelastic_flight(gamma);
    CHECK(f.flights == 2);
    CHECK(f.mean_cycle_rad == Approx(two_pi).epsilon(1e-9));
    CHECK(f.drift_factor > 0.9 * units::pi);
  }
  // Higher still, one flight from the threshold lasts between one and two periods, lands outside
  // the window and rides to the threshold two periods on: the landing is the first contact.
  for (double gamma : {5.0, 6.0}) {
    const InelasticFlight f = inelastic_flight(gamma);
    const double phi0 = std::asin(1.0 / gamma), tau = f.mean_flight_rad;
    CHECK(f.flights == 1);
    CHECK(tau > two_pi);
    CHECK(tau < 2.0 * two_pi);
    CHECK(f.mean_cycle_rad == Approx(2.0 * two_pi).epsilon(1e-12));
    CHECK(std::abs(gap(gamma, phi0, tau)) < 1e-9 * gamma);
    for (int i = 1; i < 1000; ++i) CHECK(gap(gamma, phi0, tau * i / 1000.0) > 0.0);
  }
}
