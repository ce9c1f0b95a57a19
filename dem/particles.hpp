// The particles as a structure of arrays (float64): the hot loops stream through one component
// at a time. Index order changes when the neighbour list sorts particles by cell; `id` is the
// permanent name of a particle (0 .. initial count - 1) used by probes and outputs.
#pragma once
#include <cstdint>
#include <vector>

#include "dem/vec3.hpp"

namespace vibcon::dem {

// Contacts a particle can hold with the walls at once (a valley corner plus a side wall plus
// an end wall is 4); more is a geometry error.
inline constexpr int max_wall_contacts = 6;

// The buffers a reordering writes into, one per element type, kept by the caller: each array is
// written into the buffer and swapped with it, so the buffer then holds the array's old storage
// for the next array of its type, and reorderings at the same size allocate nothing.
struct ReorderScratch {
  std::vector<double> f64;
  std::vector<std::int32_t> i32;
  std::vector<std::int64_t> i64;
  std::vector<V3> v3;
};

struct Particles {
  std::vector<double> x, y, z;        // position [m], inertial frame aligned with the trough
  std::vector<double> vx, vy, vz;     // velocity [m/s]
  std::vector<double> wx, wy, wz;     // angular velocity [rad/s]
  std::vector<double> fx, fy, fz;     // contact force [N] (gravity is added in the kick)
  std::vector<double> tx, ty, tz;     // contact torque [N m]
  std::vector<double> radius;         // [m]
  std::vector<double> mass;           // [kg]
  std::vector<double> inv_mass;       // [1/kg]
  std::vector<double> inv_inertia;    // 1 / (2/5 m r^2)
  std::vector<std::int32_t> id;
  std::vector<std::int32_t> image_x;  // periodic wraps in x, to unwrap displacements
  std::vector<double> ref_x, ref_y, ref_z;  // position at the last neighbour-list build
  // Wall-contact history: key of each wall feature touched, its tangential displacement and its
  // rolling history (the rolling law's, zero for a law without one).
  std::vector<std::int64_t> wall_key;  // max_wall_contacts per particle, -1 = empty
  std::vector<V3> wall_xi;
  std::vector<V3> wall_roll;

  std::size_t size() const { return x.size(); }
  void resize(std::size_t n);
  // Appends a particle at rest.
  void add(double px, double py, double pz, double r, double density_kg_m3, std::int32_t pid);
  // Reorders every array: new index k holds old particle order[k].
  void permute(const std::vector<std::int32_t>& order, ReorderScratch& scratch);
  // Keeps only the particles with keep[i] != 0, in order.
  void compact(const std::vector<char>& keep);

  V3 position(std::size_t i) const { return {x[i], y[i], z[i]}; }
  V3 velocity(std::size_t i) const { return {vx[i], vy[i], vz[i]}; }
  V3 spin(std::size_t i) const { return {wx[i], wy[i], wz[i]}; }
  V3 force(std::size_t i) const { return {fx[i], fy[i], fz[i]}; }
};

}  // namespace vibcon::dem
