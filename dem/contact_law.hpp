// The contact law of the DEM, composed of one law per slot (normal, tangential, rolling,
// cohesion; dem/laws/registry.hpp) and evaluated inline, so the force loop, compiled for the
// chosen combination, has no virtual call. The default combination is the Hertz-Mindlin (no
// slip) law with EDEM's constant directional rolling torque, as the paper's Table 2 states it.
//
// One contact: n is the unit normal toward particle i's centre, delta > 0 the overlap, v_rel the
// velocity of i relative to the other body at the contact point, xi the tangential displacement
// carried across steps, dt the step that the histories advance by.
#pragma once
#include "dem/contact_law_parts.hpp"
#include "dem/laws/registry.hpp"
#include "dem/vec3.hpp"

namespace vibcon {
struct Material;
}

namespace vibcon::dem {

ContactConstants particle_particle_constants(const Material& m);
ContactConstants particle_wall_constants(const Material& m);
// -2 sqrt(5/6) ln e / sqrt(ln^2 e + pi^2); 0 for e = 1, large for e -> 0.
double damping_factor_for_restitution(double e);

// Result of one contact evaluation.
struct ContactForce {
  V3 force;            // on particle i, at the contact point
  double normal = 0.0; // signed normal force (> 0 repulsive), for the caps and outputs
  double k_t = 0.0;    // the tangential stiffness of the normal law (for the rolling spring)
};

// The laws of one kind of contact with their constants, derived once from the material.
template <class N, class T, class R, class C>
struct ContactLaws {
  using Normal = N;
  using Tangential = T;
  using Rolling = R;
  using Cohesion = C;
  typename N::Constants normal;
  typename T::Constants tangential;
  typename R::Constants rolling;
  typename C::Constants cohesion;

  static ContactLaws make(const ContactConstants& c, const LawInputs& in) {
    return {N::make(c, in), T::make(c, in), R::make(c, in), C::make(c, in)};
  }

  // Force of one contact (normal, cohesion, tangential); xi is updated in place.
  ContactForce force(double r_eff, double m_eff, double delta, V3 n, V3 v_rel, V3& xi, double dt) const {
    const double v_n = dot(v_rel, n);
    const NormalForce nf = N::force(normal, r_eff, m_eff, delta, v_n);
    const V3 v_t = v_rel - v_n * n;
    const V3 f_t = T::force(tangential, nf, n, v_t, xi, dt);
    double f_n = nf.f_n;
    if constexpr (C::active) f_n += C::force(cohesion, r_eff, delta);
    return {f_n * n + f_t, f_n, nf.k_t};
  }
};

// The default combination, for tests and tools that want "the" contact law.
using DefaultContactLaws = ContactLaws<HertzNormal, MindlinTangential, ConstantTorqueRolling, NoCohesion>;

}  // namespace vibcon::dem
