// The flight of a completely inelastic bed on a floor that oscillates normal to itself, the
// classic bouncing-ball problem with restitution 0. In drive phase phi = omega t the floor's
// normal acceleration is -Gamma_e g sin(phi): the bed leaves when it passes -g (sin phi =
// 1 / Gamma_e), flies on gravity alone, lands with the floor's velocity and either rides it to
// the next take-off or, landing where the floor already pulls away faster than g, leaves again
// at once. Below Gamma_e = sqrt(1 + pi^2) each flight is shorter than a period and the motion
// repeats every period; above it the flights are iterated and averaged.
// What a thrown bed's drift needs from it is <tau^2 / 2> / <cycle> (phases in radians, a cycle
// from one take-off to the next): a bed flying for tau / omega under a gravity component a
// along the trough falls back a (tau / omega)^2 / 2 behind where it left, so it drifts at
// a / omega * drift_factor.
#pragma once

namespace vibcon {

struct InelasticFlight {
  double takeoff_phase_rad = 0.0;  // asin(1 / Gamma_e): where the first flight starts
  double mean_flight_rad = 0.0;    // mean flight, in drive phase
  double mean_cycle_rad = 0.0;     // mean take-off to take-off, in drive phase (0 without flight)
  double drift_factor = 0.0;       // <tau^2 / 2> / <cycle>, radians; 0 without flight
  int flights = 0;                 // flights averaged (1: a period-one orbit)
};

// Gamma_e: the floor's normal acceleration amplitude in units of the gravity normal to it. At
// Gamma_e <= 1 the bed never leaves (every field 0). Throws InputError when Gamma_e is not finite.
InelasticFlight inelastic_flight(double gamma_e);

}  // namespace vibcon
