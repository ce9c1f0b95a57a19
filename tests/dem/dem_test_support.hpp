// Small scenes for the DEM tests: a scenario with a smooth floor and chosen gravity, and a
// system holding hand-placed particles.
#pragma once
#include <cmath>
#include <memory>

#include "core/scenario.hpp"
#include "core/units.hpp"
#include "dem/settings.hpp"
#include "dem/system.hpp"

namespace vibcon::dem::testing {

// The paper's material on a smooth 20 x 10 mm floor with gravity g (may be 0) tilted by theta.
inline Scenario test_scenario(double gravity_m_s2 = 0.0, double incline_deg = 0.0) {
  Scenario s = paper_scenario();
  s.trough.fins = FinProfile::smooth();
  s.trough.length_m = 20e-3;
  s.trough.incline_rad = units::deg_to_rad(incline_deg);
  s.environment = Environment{"custom", gravity_m_s2};
  return s;
}

inline std::unique_ptr<DemSystem> make_system(const Scenario& s, double dt, DemSettings d = {}) {
  auto sys = std::make_unique<DemSystem>(s, d, dt);
  sys->set_ceiling(1.0);
  return sys;
}

inline void add_particle(DemSystem& sys, V3 pos, V3 vel, double radius = 0.05e-3) {
  Particles& p = sys.particles();
  const auto id = static_cast<std::int32_t>(p.size());
  p.add(pos.x, pos.y, pos.z, radius, sys.scenario().material.particle_density_kg_m3, id);
  const std::size_t i = p.size() - 1;
  p.vx[i] = vel.x;
  p.vy[i] = vel.y;
  p.vz[i] = vel.z;
}

// Index of the particle with this id (the pair list reorders particles).
inline std::size_t index_of(const DemSystem& sys, std::int32_t id) {
  const auto& ids = sys.particles().id;
  for (std::size_t i = 0; i < ids.size(); ++i)
    if (ids[i] == id) return i;
  return ids.size();
}

}  // namespace vibcon::dem::testing
