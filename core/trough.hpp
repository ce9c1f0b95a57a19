// The trough: its size, inclination and floor profile.
#pragma once
#include "core/fin_profile.hpp"
#include "core/units.hpp"

namespace vibcon {

struct Trough {
  double length_m = 0.080;
  double width_m = 0.010;
  double incline_rad = 5.0 * units::deg;  // theta, +x uphill
  FinProfile fins = FinProfile::sawtooth(2.0, 0.5, 0.4e-3);
};

void validate(const Trough& trough);

}  // namespace vibcon
