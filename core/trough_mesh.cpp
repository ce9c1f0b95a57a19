// Triangulation of the trough from its FinProfile and the STL writer.
#include "core/trough_mesh.hpp"

#include <Eigen/Geometry>
#include <iomanip>

#include "core/input_error.hpp"
#include "core/text_file.hpp"
#include "core/trough.hpp"

namespace vibcon {

Eigen::Vector3d Triangle::normal() const { return (b - a).cross(c - a).normalized(); }

namespace {

using V3 = Eigen::Vector3d;

// A planar quad p0 p1 p2 p3 (in order around it) as two triangles, wound so that their normal
// has a positive component along `inward`: callers give corners, not windings.
void add_quad(std::vector<Triangle>& out, const V3& p0, const V3& p1, const V3& p2, const V3& p3,
              const V3& inward) {
  Triangle t1{p0, p1, p2}, t2{p0, p2, p3};
  if ((p1 - p0).cross(p2 - p0).dot(inward) < 0.0) {
    t1 = {p0, p2, p1};
    t2 = {p0, p3, p2};
  }
  out.push_back(t1);
  out.push_back(t2);
}

}  // namespace

TroughMesh trough_mesh(const Trough& trough, double wall_height_m) {
  const double half_l = 0.5 * trough.length_m, half_w = 0.5 * trough.width_m;
  const double tips = trough.fins.is_smooth() ? 0.0 : trough.fins.height_m();
  TroughMesh m;
  m.top_m = trough.cover_height_m > 0.0 ? trough.cover_height_m : wall_height_m;
  if (!(m.top_m > tips))
    throw_bad_field(trough.cover_height_m > 0.0 ? "trough.cover_height_mm" : "wall height (mm)",
                    m.top_m * 1e3, "must be above the fin tips");
  const auto line = trough.fins.polyline(-half_l, half_l);
  const V3 up{0, 0, 1}, down{0, 0, -1}, plus_y{0, 1, 0}, minus_y{0, -1, 0};
  for (std::size_t i = 0; i + 1 < line.size(); ++i) {
    const double x0 = line[i].x(), z0 = line[i].y(), x1 = line[i + 1].x(), z1 = line[i + 1].y();
    if (!(x1 > x0)) continue;  // a repeated vertex at an end of the polyline
    add_quad(m.floor, {x0, -half_w, z0}, {x1, -half_w, z1}, {x1, half_w, z1}, {x0, half_w, z0}, up);
    add_quad(m.side_walls, {x0, -half_w, z0}, {x1, -half_w, z1}, {x1, -half_w, m.top_m},
             {x0, -half_w, m.top_m}, plus_y);
    add_quad(m.side_walls, {x0, half_w, z0}, {x1, half_w, z1}, {x1, half_w, m.top_m},
             {x0, half_w, m.top_m}, minus_y);
    if (trough.cover_height_m > 0.0)
      add_quad(m.cover, {x0, -half_w, m.top_m}, {x1, -half_w, m.top_m}, {x1, half_w, m.top_m},
               {x0, half_w, m.top_m}, down);
  }
  const double z_lo = line.front().y(), z_hi = line.back().y();
  add_quad(m.end_walls, {-half_l, -half_w, z_lo}, {-half_l, half_w, z_lo}, {-half_l, half_w, m.top_m},
           {-half_l, -half_w, m.top_m}, {1, 0, 0});
  if (!trough.discharge_open)
    add_quad(m.end_walls, {half_l, -half_w, z_hi}, {half_l, half_w, z_hi}, {half_l, half_w, m.top_m},
             {half_l, -half_w, m.top_m}, {-1, 0, 0});
  return m;
}

void write_stl(const std::filesystem::path& path, const std::string& solid_name,
               const std::vector<Triangle>& triangles) {
  AtomicFile f(path);
  auto& out = f.stream();
  out << std::setprecision(17) << "solid " << solid_name << '\n';
  for (const Triangle& t : triangles) {
    const V3 n = t.normal();
    out << "facet normal " << n.x() << ' ' << n.y() << ' ' << n.z() << "\n outer loop\n";
    for (const V3* v : {&t.a, &t.b, &t.c}) out << "  vertex " << v->x() << ' ' << v->y() << ' ' << v->z() << '\n';
    out << " endloop\nendfacet\n";
  }
  out << "endsolid " << solid_name << '\n';
  f.commit();
}

}  // namespace vibcon
