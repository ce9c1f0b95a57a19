// ASCII VTK legacy POLYDATA writers, each file written atomically.
#include "dem/vtk_writer.hpp"

#include <cmath>
#include <iomanip>
#include <vector>

#include "core/text_file.hpp"
#include "dem/system.hpp"

namespace vibcon::dem {

namespace {
void header(std::ostream& out, const char* title) {
  out << "# vtk DataFile Version 3.0\n" << title << "\nASCII\nDATASET POLYDATA\n";
  out << std::setprecision(9);
}
}  // namespace

void write_particles_vtk(const std::filesystem::path& path, const DemSystem& sys) {
  const Particles& p = sys.particles();
  const std::size_t n = p.size();
  AtomicFile f(path);
  auto& out = f.stream();
  header(out, "vibcon DEM particles (SI units, trough-aligned frame)");
  out << "POINTS " << n << " double\n";
  for (std::size_t i = 0; i < n; ++i) out << p.x[i] << ' ' << p.y[i] << ' ' << p.z[i] << '\n';
  out << "VERTICES " << n << ' ' << 2 * n << '\n';
  for (std::size_t i = 0; i < n; ++i) out << "1 " << i << '\n';
  out << "POINT_DATA " << n << "\nSCALARS radius double 1\nLOOKUP_TABLE default\n";
  for (std::size_t i = 0; i < n; ++i) out << p.radius[i] << '\n';
  out << "SCALARS id int 1\nLOOKUP_TABLE default\n";
  for (std::size_t i = 0; i < n; ++i) out << p.id[i] << '\n';
  out << "VECTORS velocity double\n";
  for (std::size_t i = 0; i < n; ++i) out << p.vx[i] << ' ' << p.vy[i] << ' ' << p.vz[i] << '\n';
  out << "VECTORS angular_velocity double\n";
  for (std::size_t i = 0; i < n; ++i) out << p.wx[i] << ' ' << p.wy[i] << ' ' << p.wz[i] << '\n';
  out << "VECTORS force double\n";
  for (std::size_t i = 0; i < n; ++i) out << p.fx[i] << ' ' << p.fy[i] << ' ' << p.fz[i] << '\n';
  f.commit();
}

void write_contacts_vtk(const std::filesystem::path& path, const DemSystem& sys) {
  const Particles& p = sys.particles();
  const double e_star = sys.scenario().material.effective_youngs_pp();
  // The contacts with their elastic (Hertz) normal force, so a snapshot of a state just loaded
  // from a checkpoint shows its force chains too.
  std::vector<std::pair<std::int32_t, std::int32_t>> lines;
  std::vector<double> force;
  sys.for_each_touching_pair([&](std::size_t i, std::int32_t j, double delta) {
    const double r_eff = p.radius[i] * p.radius[j] / (p.radius[i] + p.radius[j]);
    lines.emplace_back(static_cast<std::int32_t>(i), j);
    force.push_back(4.0 / 3.0 * e_star * std::sqrt(r_eff * delta) * delta);
  });
  AtomicFile f(path);
  auto& out = f.stream();
  header(out, "vibcon DEM contact network (lines between centres, elastic normal force in N)");
  // Two points per line, so a contact across the periodic boundary stays short.
  out << "POINTS " << 2 * lines.size() << " double\n";
  for (auto [i, j] : lines) {
    double dx = p.x[j] - p.x[i], dy = p.y[j] - p.y[i];
    sys.box().nearest_image(dx, dy);
    out << p.x[i] << ' ' << p.y[i] << ' ' << p.z[i] << '\n'
        << p.x[i] + dx << ' ' << p.y[i] + dy << ' ' << p.z[j] << '\n';
  }
  out << "LINES " << lines.size() << ' ' << 3 * lines.size() << '\n';
  for (std::size_t k = 0; k < lines.size(); ++k) out << "2 " << 2 * k << ' ' << 2 * k + 1 << '\n';
  out << "CELL_DATA " << lines.size() << "\nSCALARS normal_force_n double 1\nLOOKUP_TABLE default\n";
  for (double v : force) out << v << '\n';
  f.commit();
}

void write_trough_vtk(const std::filesystem::path& path, const DemSystem& sys) {
  const TroughWalls& w = sys.walls();
  const double t = sys.time();
  const double X = sys.trough_x(t), Z = sys.trough_z(t);
  double x0 = -w.half_length_m(), x1 = w.half_length_m();
  double y0 = -w.half_width_m(), y1 = w.half_width_m();
  if (w.periodic_x()) {
    x0 = sys.box().lo_x;
    x1 = x0 + sys.box().length_x;
  }
  if (w.periodic_y()) {
    y0 = sys.box().lo_y;
    y1 = y0 + sys.box().length_y;
  }
  // The floor polyline in the trough's own frame, extruded across the width.
  const auto line = w.fins().polyline(x0 - X, x1 - X);
  AtomicFile f(path);
  auto& out = f.stream();
  header(out, "vibcon trough floor");
  out << "POINTS " << 2 * line.size() << " double\n";
  for (const auto& v : line)
    out << v.x() + X << ' ' << y0 << ' ' << v.y() + Z << '\n' << v.x() + X << ' ' << y1 << ' ' << v.y() + Z << '\n';
  const std::size_t quads = line.size() - 1;
  out << "POLYGONS " << quads << ' ' << 5 * quads << '\n';
  for (std::size_t k = 0; k < quads; ++k)
    out << "4 " << 2 * k << ' ' << 2 * k + 2 << ' ' << 2 * k + 3 << ' ' << 2 * k + 1 << '\n';
  f.commit();
}

}  // namespace vibcon::dem
