// The fins' grip on the bed: (h_F / (4 d))^exponent.
#include "models/fin_grip.hpp"

#include <cmath>

#include "core/input_error.hpp"

namespace vibcon {

double fin_grip(const Scenario& s, double exponent) {
  if (exponent == 0.0 || s.trough.fins.is_smooth()) return 1.0;
  const double d = s.bed.particle_diameter_m;
  if (!(d > 0.0))
    throw InputError("bed.particle_diameter_mm must be > 0 for the layered model's fin grip "
                     "(fin_grip_exponent != 0): the grip counts the fins' height in grains");
  return std::pow(s.trough.fins.height_m() / (4.0 * d), exponent);
}

}  // namespace vibcon
