// Particle arrays: growth, reordering and removal, applied to every array alike.
#include "dem/particles.hpp"

#include <numbers>

namespace vibcon::dem {

namespace {
template <class T>
void apply_order(std::vector<T>& v, const std::vector<std::int32_t>& order, std::size_t stride,
                 std::vector<T>& out) {
  out.resize(v.size());
  for (std::size_t k = 0; k < order.size(); ++k)
    for (std::size_t s = 0; s < stride; ++s) out[k * stride + s] = v[order[k] * stride + s];
  v.swap(out);
}

std::vector<double>& buffer_for(ReorderScratch& s, const std::vector<double>&) { return s.f64; }
std::vector<std::int32_t>& buffer_for(ReorderScratch& s, const std::vector<std::int32_t>&) { return s.i32; }
std::vector<std::int64_t>& buffer_for(ReorderScratch& s, const std::vector<std::int64_t>&) { return s.i64; }
std::vector<V3>& buffer_for(ReorderScratch& s, const std::vector<V3>&) { return s.v3; }

template <class T>
void apply_keep(std::vector<T>& v, const std::vector<char>& keep, std::size_t stride) {
  std::size_t w = 0;
  for (std::size_t i = 0; i < keep.size(); ++i) {
    if (!keep[i]) continue;
    for (std::size_t s = 0; s < stride; ++s) v[w * stride + s] = v[i * stride + s];
    ++w;
  }
  v.resize(w * stride);
}

template <class F>
void for_each_array(Particles& p, F&& f) {
  for (auto* a : {&p.x, &p.y, &p.z, &p.vx, &p.vy, &p.vz, &p.wx, &p.wy, &p.wz, &p.fx, &p.fy,
                  &p.fz, &p.tx, &p.ty, &p.tz, &p.radius, &p.mass, &p.inv_mass, &p.inv_inertia,
                  &p.ref_x, &p.ref_y, &p.ref_z})
    f(*a, 1);
  f(p.id, 1);
  f(p.image_x, 1);
  f(p.wall_key, max_wall_contacts);
  f(p.wall_xi, max_wall_contacts);
  f(p.wall_roll, max_wall_contacts);
}
}  // namespace

void Particles::resize(std::size_t n) {
  for_each_array(*this, [n](auto& v, std::size_t stride) { v.resize(n * stride); });
}

void Particles::add(double px, double py, double pz, double r, double density, std::int32_t pid) {
  const std::size_t i = size();
  resize(i + 1);
  x[i] = ref_x[i] = px;
  y[i] = ref_y[i] = py;
  z[i] = ref_z[i] = pz;
  radius[i] = r;
  mass[i] = density * (4.0 / 3.0) * std::numbers::pi * r * r * r;
  inv_mass[i] = 1.0 / mass[i];
  inv_inertia[i] = 1.0 / (0.4 * mass[i] * r * r);
  id[i] = pid;
  for (int s = 0; s < max_wall_contacts; ++s) wall_key[i * max_wall_contacts + s] = -1;
}

void Particles::permute(const std::vector<std::int32_t>& order, ReorderScratch& scratch) {
  for_each_array(*this, [&](auto& v, std::size_t stride) { apply_order(v, order, stride, buffer_for(scratch, v)); });
}

void Particles::compact(const std::vector<char>& keep) {
  for_each_array(*this, [&](auto& v, std::size_t stride) { apply_keep(v, keep, stride); });
}

}  // namespace vibcon::dem
