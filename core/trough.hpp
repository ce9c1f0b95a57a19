// The trough: its size, inclination, floor profile, cover plate and discharge end.
#pragma once
#include "core/fin_profile.hpp"
#include "core/units.hpp"

namespace vibcon {

struct Trough {
  double length_m = 0.080;
  double width_m = 0.010;
  double incline_rad = 5.0 * units::deg;  // theta, +x uphill
  FinProfile fins = FinProfile::sawtooth(2.0, 0.5, 0.4e-3);
  // Cover plate height above the valley floor (z = 0); 0: no cover (the paper does not give it).
  double cover_height_m = 0.0;
  // Open +x end: particles leaving it fall into the silo (removed and counted by the DEM).
  bool discharge_open = false;
};

void validate(const Trough& trough);

}  // namespace vibcon
