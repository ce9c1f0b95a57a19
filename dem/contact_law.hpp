// The Hertz-Mindlin (no slip) contact law with rolling resistance, as the paper's Table 2 and
// EDEM state it: the one contact law of the DEM, inline so the force loop stays non-virtual.
//
// Normal:     F_n = 4/3 E* sqrt(R*) delta^(3/2) - 2 sqrt(5/6) beta sqrt(S_n m*) v_n
// Tangential: F_t = -S_t xi - 2 sqrt(5/6) beta sqrt(S_t m*) v_t, |F_t| <= mu_s |F_n|
// with S_n = 2 E* sqrt(R* delta), S_t = 8 G* sqrt(R* delta), beta = ln e / sqrt(ln^2 e + pi^2),
// xi the tangential displacement of the contact. The damping is left unclipped: the normal
// force may turn slightly attractive just before separation, as the derivation of beta
// assumes; this is what makes the realised restitution equal e at every impact speed
// (clipping would raise e = 0.3 to about 0.40).
#pragma once
#include "dem/vec3.hpp"

namespace vibcon {
struct Material;
}

namespace vibcon::dem {

// How the rolling-resistance torque is oriented (EDEM's constant directional torque).
enum class RollingModel {
  RelativeSpin,  // -mu_r |F_n| R_i unit(omega_i - omega_j): no torque on a pair rolling together
  OwnSpin,       // -mu_r |F_n| R_i unit(omega_i): EDEM's per-particle form
};

// The constants of one kind of contact (particle-particle or particle-wall), derived once.
struct ContactConstants {
  double youngs_eff = 0.0;      // E*
  double shear_eff = 0.0;       // G*
  double damping_factor = 0.0;  // -2 sqrt(5/6) beta >= 0
  double friction = 0.0;        // mu_s
  double rolling = 0.0;         // mu_r
};

ContactConstants particle_particle_constants(const Material& m);
ContactConstants particle_wall_constants(const Material& m);
// -2 sqrt(5/6) ln e / sqrt(ln^2 e + pi^2); 0 for e = 1, large for e -> 0.
double damping_factor_for_restitution(double e);

// Result of one contact evaluation.
struct ContactForce {
  V3 force;            // on particle i, at the contact point
  double normal = 0.0; // signed normal force (> 0 repulsive), for the Coulomb cap and outputs
};

// One contact. n: unit normal pointing toward particle i's centre; delta > 0: overlap;
// v_rel: velocity of i relative to the other body at the contact point; xi: tangential
// displacement, carried across steps (updated in place); dt: the step that xi advances by.
inline ContactForce hertz_mindlin(const ContactConstants& c, double r_eff, double m_eff,
                                  double delta, V3 n, V3 v_rel, V3& xi, double dt) {
  const double sqrt_rd = std::sqrt(r_eff * delta);
  const double s_n = 2.0 * c.youngs_eff * sqrt_rd;
  const double s_t = 8.0 * c.shear_eff * sqrt_rd;
  const double v_n = dot(v_rel, n);
  const double f_n = (2.0 / 3.0) * s_n * delta - c.damping_factor * std::sqrt(s_n * m_eff) * v_n;
  const V3 v_t = v_rel - v_n * n;

  // Keep xi in the current tangent plane at its old length, then advance it.
  const double xi_n = dot(xi, n);
  if (xi_n != 0.0) {
    const double old2 = norm2(xi);
    xi -= xi_n * n;
    const double new2 = norm2(xi);
    if (new2 > 0.0) xi = std::sqrt(old2 / new2) * xi;
  }
  xi += dt * v_t;

  const double eta_t = c.damping_factor * std::sqrt(s_t * m_eff);
  V3 f_t = -1.0 * (s_t * xi + eta_t * v_t);
  const double cap = c.friction * std::fabs(f_n);
  const double ft2 = norm2(f_t);
  if (ft2 > cap * cap) {
    // Sliding: the force sits on the Coulomb cone and the spring holds what that force implies.
    f_t = (cap / std::sqrt(ft2)) * f_t;
    xi = s_t > 0.0 ? (-1.0 / s_t) * (f_t + eta_t * v_t) : V3{};
  }
  return {f_n * n + f_t, f_n};
}

// Rolling-resistance torque magnitude mu_r |F_n| R along -unit(spin), limited so that it cannot
// reverse the spin within one step: mobility = sum of R_k / I_k of the bodies it acts on.
// Returns the torque on body i.
inline V3 rolling_torque(double mu_r, double f_n, double radius_i, V3 spin, double mobility,
                         double dt) {
  const double w2 = norm2(spin);
  if (w2 == 0.0 || mu_r == 0.0) return {};
  const double w = std::sqrt(w2);
  double scale = mu_r * std::fabs(f_n);  // torque per unit radius
  const double stop = w / (mobility * dt);
  if (scale > stop) scale = stop;
  return (-scale * radius_i / w) * spin;
}

}  // namespace vibcon::dem
