// The physical bounds every model's answer must keep: every output finite, fractions within
// [0, 1], and no velocity faster than the drive plus free fall over the simulated window
// (|v| <= A w (1 + normal ratio) + g t). An answer outside them is a failure of the model at
// that input, reported as such (std::runtime_error naming the quantity and the bound), never
// a result.
#pragma once
#include "core/scenario.hpp"
#include "models/model.hpp"

namespace vibcon {

// The bound on any velocity of this run [m/s].
double velocity_bound_m_s(const Scenario& s, int periods_simulated);

// Throws std::runtime_error when p breaks a bound; `model` names it in the message.
void check_physical_bounds(const Prediction& p, const Scenario& s, const std::string& model);

}  // namespace vibcon
