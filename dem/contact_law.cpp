// Contact constants from the material table: derived here once for every contact.
#include "dem/contact_law.hpp"

#include <cmath>
#include <numbers>

#include "core/material.hpp"

namespace vibcon::dem {

double damping_factor_for_restitution(double e) {
  if (e >= 1.0) return 0.0;
  if (e <= 0.0) e = 1e-12;  // ln 0 diverges; a near-zero e is fully damped in practice
  const double ln_e = std::log(e);
  const double beta = ln_e / std::sqrt(ln_e * ln_e + std::numbers::pi * std::numbers::pi);
  return -2.0 * std::sqrt(5.0 / 6.0) * beta;
}

ContactConstants particle_particle_constants(const Material& m) {
  return {m.effective_youngs_pp(), m.effective_shear_pp(),
          damping_factor_for_restitution(m.restitution_pp), m.friction_pp, m.rolling_pp,
          m.restitution_pp};
}

ContactConstants particle_wall_constants(const Material& m) {
  return {m.effective_youngs_pw(), m.effective_shear_pw(),
          damping_factor_for_restitution(m.restitution_pw), m.friction_pw, m.rolling_pw,
          m.restitution_pw};
}

}  // namespace vibcon::dem
