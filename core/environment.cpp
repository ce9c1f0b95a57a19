// Named gravities. Earth uses the paper's 9.8 m/s2 so that its Gamma values are reproduced.
#include "core/environment.hpp"

#include "core/input_error.hpp"

namespace vibcon {

Environment environment_for_planet(const std::string& planet) {
  if (planet == "earth") return {"earth", 9.8};
  if (planet == "moon") return {"moon", 1.62};
  if (planet == "mars") return {"mars", 3.71};
  throw_bad_field("environment.planet", "\"" + planet + "\"",
                  "must be one of earth, moon, mars (or give environment.gravity_m_s2)");
}

}  // namespace vibcon
