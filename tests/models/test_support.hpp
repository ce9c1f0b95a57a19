// Small helpers shared by the model tests: scenarios at chosen operating points.
#pragma once
#include <cmath>

#include "core/design_variables.hpp"
#include "core/scenario.hpp"
#include "core/units.hpp"

namespace vibcon::test {

inline Scenario at(double amplitude_mm, double frequency_hz, double incline_deg = 5.0) {
  Scenario s = paper_scenario();
  set_design_variable(s, "amplitude_mm", amplitude_mm);
  set_design_variable(s, "frequency_hz", frequency_hz);
  set_design_variable(s, "incline_deg", incline_deg);
  return s;
}

// Amplitude [m] that gives a peak drive acceleration of gamma * g at frequency f.
inline double amplitude_for_gamma(double gamma, double frequency_hz, double g = 9.8) {
  const double w = 2.0 * units::pi * frequency_hz;
  return gamma * g / (w * w);
}

}  // namespace vibcon::test
