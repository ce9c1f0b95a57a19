// The oblique-vibration model: the classical vibratory conveyor, a body on the (finned or
// smooth) floor under the drive X(t) along the floor and the trough's modal normal motion
// Z(t) = r(f) A sin(omega t + psi(f)) (core/trough_modes), so that the resultant vibration is
// oblique near the first bending resonance. The normal force is m (g cos theta + Z''), sliding
// is Coulomb, the body is thrown when the normal force vanishes and lands with an impact. The
// hybrid body itself is the single-body model's (simulate_single_body): this model owns the
// modal motion, its free parameters and the throw number, not a second integrator.
#pragma once
#include "core/trough_modes.hpp"
#include "models/model.hpp"

namespace vibcon {

class ObliqueModel : public Model {
 public:
  std::string name() const override { return "oblique"; }
  std::string description() const override;
  std::vector<FreeParameter> parameters() const override;
  ModelCapabilities capabilities() const override { return {.own_trough_mode = true}; }
  Prediction predict(const Scenario& s, const ParameterValues& values,
                     const PredictOptions& options) const override;
};

// The trough modes the model runs with: the first mode from its parameters, a second mode
// from the scenario's [trough_modes] when it has one.
TroughModes oblique_trough_modes(const Scenario& s, const ParameterValues& resolved);

// Throw number Gamma_n = A r omega^2 / (g cos theta): the body on a flat floor leaves it in
// each period when Gamma_n > 1 (its normal force m (g cos theta + Z'') vanishes).
double throw_number(const Scenario& s);

}  // namespace vibcon
