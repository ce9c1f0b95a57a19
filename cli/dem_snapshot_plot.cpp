// The DEM snapshot side view (see dem_snapshot_plot.hpp).
#include "cli/dem_snapshot_plot.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>

#include "core/text_file.hpp"
#include "core/units.hpp"
#include "dem/vtk_reader.hpp"

namespace vibcon::cli {

namespace fs = std::filesystem;

std::vector<fs::path> particle_snapshots(const fs::path& run_dir) {
  std::vector<fs::path> files;
  std::error_code ec;
  if (!fs::is_directory(run_dir / "vtk", ec)) return files;
  for (const auto& e : fs::directory_iterator(run_dir / "vtk", ec)) {
    const std::string name = e.path().filename().string();
    if (name.rfind("particles_", 0) == 0 && e.path().extension() == ".vtk") files.push_back(e.path());
  }
  std::sort(files.begin(), files.end());  // zero-padded indices sort in time order
  return files;
}

namespace {

// trough_NNNNNN.vtk beside particles_NNNNNN.vtk.
fs::path trough_file_of(const fs::path& particles_vtk) {
  std::string name = particles_vtk.filename().string();
  name.replace(0, std::string("particles").size(), "trough");
  return particles_vtk.parent_path() / name;
}

std::string snapshot_number(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%.6g", v);
  return b;
}

}  // namespace

SnapshotPlot plan_snapshot_plot(const fs::path& particles_vtk, const std::string& data_prefix, const std::string& title,
                                std::size_t max_drawn) {
  const dem::VtkPoints p = dem::read_vtk_points(particles_vtk);
  if (!p.scalars.count("radius") || !p.vectors.count("velocity"))
    throw std::runtime_error("VTK file " + particles_vtk.string() + " has no radius or velocity: not a particle snapshot");
  SnapshotPlot plot;
  plot.particles = p.points.size();
  // A page stays light: a large bed is drawn one particle in `stride`.
  const std::size_t stride = std::max<std::size_t>(1, (plot.particles + max_drawn - 1) / std::max<std::size_t>(1, max_drawn));
  std::ostringstream dat;
  double v_max = 0.0;
  double x_lo = INFINITY, x_hi = -INFINITY, z_lo = INFINITY, z_hi = -INFINITY;
  for (std::size_t i = 0; i < plot.particles; i += stride) {
    const double x = units::m_to_mm(p.points[i][0]), z = units::m_to_mm(p.points[i][2]);
    const double r = units::m_to_mm(p.scalars.at("radius")[i]);
    const double vx = units::m_to_mm(p.vectors.at("velocity")[i][0]);
    v_max = std::max(v_max, std::abs(vx));
    x_lo = std::min(x_lo, x - r), x_hi = std::max(x_hi, x + r), z_lo = std::min(z_lo, z - r), z_hi = std::max(z_hi, z + r);
    dat << x << ' ' << z << ' ' << r << ' ' << vx << '\n';
    ++plot.drawn;
  }
  write_file_atomically(data_prefix + ".particles.dat", dat.str());
  // The view is the bed with a margin, not the whole trough: a heap is a few mm in an 80 mm trough.
  if (plot.drawn == 0) x_lo = -1.0, x_hi = 1.0, z_lo = 0.0, z_hi = 1.0;
  const double margin = std::max(0.5, 0.1 * (x_hi - x_lo));
  x_lo -= margin, x_hi += margin;
  std::string floor_plot;
  const fs::path trough = trough_file_of(particles_vtk);
  std::error_code ec;
  if (fs::exists(trough, ec)) {
    // The floor surface is the polyline extruded across the width: every other point is one
    // edge. Its vertices in the view, and one beyond on either side, so the line reaches the edge.
    const dem::VtkPoints t = dem::read_vtk_points(trough);
    std::ostringstream f;
    for (std::size_t k = 0; k < t.points.size(); k += 2) {
      const double x = units::m_to_mm(t.points[k][0]), z = units::m_to_mm(t.points[k][2]);
      const double x_prev = k >= 2 ? units::m_to_mm(t.points[k - 2][0]) : x;
      const double x_next = k + 2 < t.points.size() ? units::m_to_mm(t.points[k + 2][0]) : x;
      if (x_next < x_lo || x_prev > x_hi) continue;
      f << x << ' ' << z << '\n';
      z_lo = std::min(z_lo, z);
    }
    write_file_atomically(data_prefix + ".floor.dat", f.str());
    floor_plot = ", '" + data_prefix + ".floor.dat' using 1:2 with lines lw 2 lc rgb '#444444' title 'floor'";
  }
  const double z_margin = 0.05 * (z_hi - z_lo) + 0.1;
  if (v_max == 0.0) v_max = 1.0;
  std::string s = "set title \"" + title + (stride > 1 ? " (one particle in " + std::to_string(stride) + " drawn)" : "") +
                  "\" noenhanced\n";
  s += "set size ratio -1\nset xlabel 'x along the trough [mm]'\nset ylabel 'z [mm]'\nset grid\n";
  s += "set xrange [" + snapshot_number(x_lo) + ":" + snapshot_number(x_hi) + "]\nset yrange [" + snapshot_number(z_lo - z_margin) + ":" + snapshot_number(z_hi + z_margin) + "]\n";
  s += "set key below\nset palette defined (-1 '#2166ac', 0 '#f7f7f7', 1 '#b2182b')\n";
  s += "set cbrange [-" + snapshot_number(v_max) + ":" + snapshot_number(v_max) + "]\nset cblabel 'v_x [mm/s]' noenhanced\n";
  s += "set style fill solid 0.9 noborder\n";
  s += "plot '" + data_prefix + ".particles.dat' using 1:2:3:4 with circles lc palette title 'particles (side view)'" +
       floor_plot + "\n";
  plot.script = s;
  return plot;
}

}  // namespace vibcon::cli
