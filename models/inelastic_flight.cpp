// The completely inelastic bed's flights: take-off, landing by a scan and bisection of the gap
// between bed and floor, and the average over flights where they do not repeat each period.
#include "models/inelastic_flight.hpp"

#include <cmath>

#include "core/input_error.hpp"
#include "core/units.hpp"

namespace vibcon {

namespace {

// Phases in radians, lengths in g / omega^2 units: the floor sits at Gamma sin(phi).
struct Launch {
  double gamma;
  double phase;  // take-off phase
  // Gap between the bed and the floor at phase phi >= phase: the bed leaves with the floor's
  // height and velocity and falls at 1.
  double gap(double phi) const {
    const double s = phi - phase;
    return gamma * std::sin(phase) + gamma * std::cos(phase) * s - 0.5 * s * s - gamma * std::sin(phi);
  }
};

// First phase after the take-off where the gap closes. The gap grows as s^3 at a take-off on the
// threshold and as s^2 after one beyond it, and a flight never lasts longer than the fall from
// the floor's top speed, 2 (Gamma + 1) in phase, so a scan in steps small against a period
// finds the first sign change.
double landing_phase(const Launch& l) {
  constexpr double step = 1e-2;
  const double longest = 2.0 * (l.gamma + 1.0) + 1.0;
  double a = l.phase + step;
  if (l.gap(a) < 0.0) a = l.phase + 1e-6;  // a launch that hardly leaves
  for (double b = a + step; b <= l.phase + longest + step; a = b, b += step) {
    if (l.gap(b) >= 0.0) continue;
    for (int i = 0; i < 60; ++i) {
      const double m = 0.5 * (a + b);
      (l.gap(m) >= 0.0 ? a : b) = m;
    }
    return 0.5 * (a + b);
  }
  return l.phase + longest;  // not reached: the fall above ends within `longest`
}

}  // namespace

InelasticFlight inelastic_flight(double gamma_e) {
  if (!std::isfinite(gamma_e))
    throw InputError("inelastic flight: Gamma_e = " + std::to_string(gamma_e) + " must be finite");
  InelasticFlight f;
  if (gamma_e <= 1.0) return f;
  const double two_pi = 2.0 * units::pi;
  const double threshold = std::asin(1.0 / gamma_e);  // the floor pulls away faster than g from here
  f.takeoff_phase_rad = threshold;
  // Deterministic: every run starts at the first take-off and follows the same flights until
  // they repeat: a take-off at the threshold again closes an orbit through the first flight; one
  // at the same phase as the flight before is a one-flight orbit reached after a transient (a
  // bed landing inside the window leaves again at once), and that flight alone is the answer.
  constexpr int max_flights = 64;
  double takeoff = threshold, sum_tau = 0.0, sum_half_tau2 = 0.0, sum_cycle = 0.0;
  auto report = [&](double tau, double half_tau2, double cycle, int flights) {
    f.mean_flight_rad = tau / flights;
    f.mean_cycle_rad = cycle / flights;
    f.drift_factor = half_tau2 / cycle;
    f.flights = flights;
  };
  for (int n = 1; n <= max_flights; ++n) {
    const double land = landing_phase(Launch{gamma_e, takeoff});
    const double tau = land - takeoff;
    // Landing where the floor still pulls away faster than g, the bed leaves again at once;
    // elsewhere it rides the floor to the next period's threshold.
    const double within = std::fmod(land, two_pi);
    const double next = std::sin(within) >= 1.0 / gamma_e
                            ? land
                            : threshold + two_pi * std::ceil((land - threshold) / two_pi);
    sum_tau += tau;
    sum_half_tau2 += 0.5 * tau * tau;
    sum_cycle += next - takeoff;
    if (std::abs(std::remainder(next - threshold, two_pi)) < 1e-9) {
      report(sum_tau, sum_half_tau2, sum_cycle, n);
      return f;
    }
    if (n > 1 && std::abs(std::remainder(next - takeoff, two_pi)) < 1e-9) {
      report(tau, 0.5 * tau * tau, next - takeoff, 1);
      return f;
    }
    takeoff = next;
  }
  report(sum_tau, sum_half_tau2, sum_cycle, max_flights);
  return f;
}

}  // namespace vibcon
