// Gravity of the site: Earth as in the paper (9.8), Moon, Mars, or any value; the gas in the
// bed's pores.
#pragma once
#include <string>

namespace vibcon {

struct Environment {
  std::string planet = "earth";  // "earth", "moon", "mars" or "custom"
  double gravity_m_s2 = 9.8;
  // Dynamic viscosity of the gas in the bed's pores [Pa s]: air 1.8e-5; 0 a vacuum (the Moon).
  // Only the DEM uses it (dem/gas_drag.hpp); 0 by default, as every run before it existed.
  double gas_viscosity_pa_s = 0.0;
};

// Environment for a named planet; throws InputError for an unknown name.
Environment environment_for_planet(const std::string& planet);

}  // namespace vibcon
