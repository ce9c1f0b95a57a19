// The gentle faces' throw in the layered model. A bed that follows the fins rises on a gentle
// face at V tan(beta) while the trough moves at V, so once the face's normal acceleration
// Gamma tan(beta) (in g) passes an onset the faces launch grains off the bed; the DEM shows
// that above Gamma ~4 the bed's conveying follows Gamma tan(beta), not the slope. The thrown
// fraction phi = (Gamma tan(beta) - onset) / span, in [0, 1], is in flight over the fins and
// not ratcheted; it lands behind where it left. Its backward drift is the trough's travel under
// it while it flies, A omega times its flight time per period, and the flight time grows with
// the lift above the onset (a harder launch flies longer), so to first order the thrown bed
// drifts at drift * A omega * (Gamma tan(beta) - onset), and keeps speeding up past full throw
// as the DEM's fast backward flows do. While it flies, gravity's component along the trough
// pulls it downhill as well: taken as the flight of a completely inelastic bed
// (models/inelastic_flight) on a floor whose lift exceeds the onset's by Gamma tan(beta) - onset,
// it falls back g sin(theta) t_f^2 / 2 each flight, which adds gravity_share * g_along / omega *
// drift_factor to the drift (1: the ballistic share; the DEM's held-out runs at high lift show
// the missing slope, about -0.7 mm/s per degree, docs/models.md). Every layer's period mean v
// becomes (1 - phi) v + phi * (that drift). The throw is slow against the drive, so the chains' ODE is
// left as it is, as with the film.
#pragma once
#include <vector>

#include "core/scenario.hpp"

namespace vibcon {

struct GentleThrowLaw {
  bool enabled = false;    // off: the layered model without the throw
  double onset_lift = 1.0;  // Gamma tan(beta) at which the gentle faces start throwing
  double span_lift = 1.0;   // Gamma tan(beta) above the onset at which the whole bed is thrown
  double drift = 0.0;       // thrown bed's backward drift per unit of A omega and of lift above onset
  double lift_scale = 1.0;  // cohesion's share: the lift is Gamma tan(beta) * lift_scale (models/cohesion_load)
  double gravity_share = 1.0;  // of the ballistic downhill fall during flight (0: the slope is ignored)
};

struct GentleThrow {
  double lift = 0.0;                 // the gentle faces' lift Gamma tan(beta) (0 on a smooth floor)
  double thrown_fraction = 0.0;      // phi, in [0, 1]
  double drift_m_s = 0.0;            // the thrown bed's velocity relative to the trough
  double gravity_drift_m_s = 0.0;    // the part of it from the slope's pull during flight
  double bed_mean_m_s = 0.0;         // the bed's mean velocity after the throw
  std::vector<double> layer_mean_m_s;  // each layer's mean after the throw, bottom first
};

// Gamma tan(beta); 0 on a smooth floor, which has no gentle face.
double gentle_lift(const Scenario& s);

// The layers' period means (bottom first) after the gentle faces' throw. Disabled, on a smooth
// floor or below the onset they are returned as they are.
GentleThrow gentle_throw(const Scenario& s, const std::vector<double>& layer_m_s,
                         const GentleThrowLaw& law);

}  // namespace vibcon
