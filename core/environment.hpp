// Gravity of the site: Earth as in the paper (9.8), Moon, Mars, or any value.
#pragma once
#include <string>

namespace vibcon {

struct Environment {
  std::string planet = "earth";  // "earth", "moon", "mars" or "custom"
  double gravity_m_s2 = 9.8;
};

// Environment for a named planet; throws InputError for an unknown name.
Environment environment_for_planet(const std::string& planet);

}  // namespace vibcon
