// Physical bounds of model answers.
#include "models/physical_bounds.hpp"

#include <cmath>
#include <stdexcept>

#include "core/input_error.hpp"
#include "core/units.hpp"

namespace vibcon {

double velocity_bound_m_s(const Scenario& s, int periods_simulated) {
  const Drive& d = s.drive;
  const double drive = d.amplitude_m() * d.omega() * (1.0 + d.normal().amplitude_ratio);
  return drive + s.gravity() * std::max(periods_simulated, 1) * d.period_s();
}

void check_physical_bounds(const Prediction& p, const Scenario& s, const std::string& model) {
  auto fail = [&](const std::string& what) {
    throw std::runtime_error(model + ": the answer breaks a physical bound (" + what +
                             "); the model cannot answer this input");
  };
  auto finite = [&](const std::string& name, double v) {
    if (!std::isfinite(v)) fail(name + " is not finite");
  };
  finite("v_c", p.conveying_velocity_m_s);
  finite("the period spread", p.period_spread_m_s);
  finite("the standard error", p.standard_error_m_s);
  finite("R_c", p.conveying_rate_per_s);
  finite("Gamma", p.vibration_strength);
  finite("tips crossed per period", p.tips_crossed_per_period);
  for (const auto& [name, v] : p.extra) finite(name, v);
  if (!(p.stick_fraction >= 0.0 && p.stick_fraction <= 1.0))
    fail("stick fraction " + format_number(p.stick_fraction) + " outside [0, 1]");
  const double bound = velocity_bound_m_s(s, p.periods_simulated);
  auto within = [&](const std::string& name, double v_m_s) {
    if (std::abs(v_m_s) > bound)
      fail(name + " = " + format_number(units::m_to_mm(v_m_s)) + " mm/s is faster than the drive plus free fall over " +
           std::to_string(p.periods_simulated) + " periods, " + format_number(units::m_to_mm(bound)) + " mm/s");
  };
  within("v_c", p.conveying_velocity_m_s);
  // Every velocity the model reports among its extras (layer means, film and throw drifts).
  for (const auto& [name, v] : p.extra) {
    const auto n = name.size();
    if (n > 5 && name.compare(n - 5, 5, "_mm_s") == 0) within(name, units::mm_to_m(v));
  }
}

}  // namespace vibcon
