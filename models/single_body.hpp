// The single body on a sawtooth: a sphere of the bed's particle diameter (a point mass when
// d = 0) on the fin profile, in the trough frame, under tilted gravity and the pseudo-force of
// the drive (along and, when given, normal to the floor). A hybrid system: stick, slide on a
// face or over a tip arc (Coulomb friction), stick in a valley corner, flight; impacts with
// restitution and a friction impulse. Each smooth phase is integrated by CVODE and every switch
// is one of its roots. The sphere slides without rolling: the model is the lumped particle of
// the classical conveyor theory, with the geometry of the real fins.
#pragma once
#include "models/model.hpp"

namespace vibcon {

class SingleBodyModel : public Model {
 public:
  std::string name() const override { return "single-body"; }
  std::string description() const override;
  std::vector<FreeParameter> parameters() const override;
  Prediction predict(const Scenario& s, const ParameterValues& values,
                     const PredictOptions& options) const override;
};

// The body's contact properties, resolved from the scenario and the model parameters.
struct BodyContact {
  double friction;     // mu
  double restitution;  // e
};
BodyContact single_body_contact(const Scenario& s, const ParameterValues& resolved);

// Runs the hybrid simulation with explicit contact properties; shared by the models built on
// the single body (the oblique-vibration model drives it with the trough's modal motion).
Prediction simulate_single_body(const Scenario& s, const BodyContact& contact,
                                const PredictOptions& options);

}  // namespace vibcon
