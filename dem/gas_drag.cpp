// The Darcy drag of the pore gas, column by column (see gas_drag.hpp).
#include "dem/gas_drag.hpp"

#include <algorithm>
#include <cmath>

#include "core/units.hpp"

namespace vibcon::dem {

namespace {

constexpr double sphere_volume_factor = 4.0 / 3.0 * units::pi;  // V = this * r^3

// Columns about this wide: one fin pitch (a smooth floor: 1 mm), so each holds a whole period
// of the floor and a few hundred grains of a 0.1 mm bed per layer.
double column_target_m(const Scenario& s) {
  const double pitch = s.trough.fins.pitch_m();
  return pitch > 0.0 ? pitch : 1e-3;
}

}  // namespace

GasDrag::GasDrag(const Scenario& s, double half_length_m, double half_width_m, bool periodic_x, bool periodic_y)
    : viscosity_(s.environment.gas_viscosity_pa_s),
      layer_height_(2.0 * s.bed.particle_diameter_m),
      x0_(-half_length_m),
      y0_(-half_width_m),
      periodic_x_(periodic_x),
      periodic_y_(periodic_y),
      fin_height_(s.trough.fins.is_smooth() ? 0.0 : s.trough.fins.height_m()) {
  const double target = column_target_m(s);
  nx_ = std::max(1, static_cast<int>(std::lround(2.0 * half_length_m / target)));
  ny_ = std::max(1, static_cast<int>(std::lround(2.0 * half_width_m / target)));
  column_dx_ = 2.0 * half_length_m / nx_;
  column_dy_ = 2.0 * half_width_m / ny_;
  if (!(layer_height_ > 0.0)) layer_height_ = 2.0 * s.bed.diameter_max_m;
}

double GasDrag::permeability_m2(double phi, double d32) {
  const double open = 1.0 - phi;
  return d32 * d32 * open * open * open / (180.0 * phi * phi);
}

double GasDrag::open_fraction(double z0, double z1) const {
  if (fin_height_ <= 0.0 || z0 >= fin_height_) return 1.0;
  // Mean of min(z / h_F, 1) over [z0, z1].
  const double top = std::min(z1, fin_height_);
  const double inside = (top * top - z0 * z0) / (2.0 * fin_height_);
  return (inside + std::max(0.0, z1 - fin_height_)) / (z1 - z0);
}

void GasDrag::compute(const Particles& p, double X, double Z, double floor_vz, std::vector<double>& fz_out) {
  const std::size_t n = p.size();
  fz_out.assign(n, 0.0);
  if (!active() || n == 0) return;
  const std::size_t columns = static_cast<std::size_t>(nx_) * static_cast<std::size_t>(ny_);
  cell_of_.resize(n);
  int top_layer = 0;
  auto index = [](double u, double origin, double width, int count, bool periodic) {
    long k = static_cast<long>(std::floor((u - origin) / width));
    if (periodic) k = ((k % count) + count) % count;
    return static_cast<int>(std::clamp(k, 0L, static_cast<long>(count - 1)));
  };
  for (std::size_t i = 0; i < n; ++i) {
    const int layer = std::max(0, static_cast<int>(std::floor((p.z[i] - Z) / layer_height_)));
    const int col = index(p.x[i] - X, x0_, column_dx_, nx_, periodic_x_) * ny_ + index(p.y[i], y0_, column_dy_, ny_, periodic_y_);
    cell_of_[i] = layer * static_cast<int>(columns) + col;
    top_layer = std::max(top_layer, layer);
  }
  const std::size_t cells = static_cast<std::size_t>(top_layer + 1) * columns;
  if (r3_.size() < cells) {
    momentum_.resize(cells);
    r3_.resize(cells);
    r2_.resize(cells);
  }
  std::fill_n(momentum_.begin(), cells, 0.0);
  std::fill_n(r3_.begin(), cells, 0.0);
  std::fill_n(r2_.begin(), cells, 0.0);
  for (std::size_t i = 0; i < n; ++i) {
    const double r = p.radius[i];
    const int c = cell_of_[i];
    momentum_[c] += r * r * r * (p.vz[i] - floor_vz);  // volume-weighted, up to 4/3 pi
    r3_[c] += r * r * r;
    r2_[c] += r * r;
  }
  // Reuse momentum_ as the force per unit particle volume of each cell.
  const double cell_area = column_dx_ * column_dy_;
  for (std::size_t c = 0; c < cells; ++c) {
    if (r3_[c] <= 0.0) continue;
    const double solid_volume = sphere_volume_factor * r3_[c];
    const int layer = static_cast<int>(c / columns);
    const double z0 = layer * layer_height_, z1 = z0 + layer_height_;
    const double open_volume = cell_area * layer_height_ * open_fraction(z0, z1);
    const double phi = std::min(solid_volume / open_volume, gas_drag_max_solid_fraction);
    const double d32 = 2.0 * r3_[c] / r2_[c];
    const double mean_vz = momentum_[c] / r3_[c];
    // (mu / k) q per unit bed volume, q = -mean_vz; per unit particle volume divided by phi.
    momentum_[c] = -viscosity_ / permeability_m2(phi, d32) * mean_vz / phi;
  }
  for (std::size_t i = 0; i < n; ++i) {
    const double r = p.radius[i];
    fz_out[i] = momentum_[cell_of_[i]] * sphere_volume_factor * r * r * r;
  }
}

}  // namespace vibcon::dem
