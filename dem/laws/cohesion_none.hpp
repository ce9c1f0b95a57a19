// Cohesion law "none" (the default): dry, cohesionless grains. The slot takes a law that adds
// an attractive normal force while the spheres overlap (a simplified JKR, LIGGGHTS'
// `cohesion sjkr`: F = -k_c pi R* delta, would be one file like this one).
#pragma once
#include <array>
#include <string_view>

#include "dem/contact_law_parts.hpp"

namespace vibcon::dem {

struct NoCohesion {
  static constexpr std::string_view name = "none";
  static constexpr std::array<LawParameter, 0> parameters{};
  static constexpr bool active = false;  // the force loop skips the slot

  struct Constants {};
  static Constants make(const ContactConstants&, const LawInputs&) { return {}; }
  static void check(const LawInputs&) {}

  // Signed normal force added to the normal law's (< 0: attraction).
  static double force(const Constants&, double /*r_eff*/, double /*delta*/) { return 0.0; }
};

}  // namespace vibcon::dem
