// Drag of the gas in the pores of the bed (air on Earth; none on the Moon). A fine bed cannot
// lift off the floor, or fall back onto it, faster than the gas can flow through its pores to
// fill or leave the gap below: for 0.1 mm sand the Darcy pressure that a 2 cm/s lift needs is
// the weight of the bed. The model is one-dimensional in each column of the bed:
//   - the trough is divided into columns (one fin pitch along x, about one pitch across y) and
//     each column into layers two mean diameters high, from the valley floor up;
//   - the floor is impermeable, so across any level of a column the gas flux balances the
//     solid flux: the gas flows through the solids at the superficial velocity q = -(v_s - w),
//     with v_s the layer's mean normal velocity and w the floor's;
//   - Darcy's law with the Carman-Kozeny permeability k = d32^2 (1 - phi)^3 / (180 phi^2) of the
//     layer's solid fraction phi and Sauter diameter d32 gives the force on the solids per unit
//     volume of bed, (mu / k) q; each particle takes its share by volume, V_i / phi.
// Only the normal direction is resisted: along the trough the gas in the pores moves with the
// bed. Lateral gas flow between columns (into the gap from a heap's flanks) is neglected, so
// the resistance of a narrow heap is an upper bound. Off (mu = 0) it adds nothing and the run
// is the gas-free one, bit for bit.
#pragma once
#include <vector>

#include "core/scenario.hpp"
#include "dem/particles.hpp"

namespace vibcon::dem {

// The densest a layer of spheres packs (random close packing); a layer counted denser than this
// (a thin layer partly inside the fins) is taken at it, so k stays finite.
inline constexpr double gas_drag_max_solid_fraction = 0.64;

class GasDrag {
 public:
  // The columns span [-half_length, half_length] x [-half_width, half_width] of the trough frame.
  GasDrag(const Scenario& s, double half_length_m, double half_width_m, bool periodic_x, bool periodic_y);

  bool active() const { return viscosity_ > 0.0; }

  // The gas force on every particle (normal component only) for positions in the lab frame,
  // the trough at local origin (X, Z) moving normally at floor_vz. Particles below the valley
  // floor level (none in a valid state) count in the lowest layer.
  void compute(const Particles& p, double X, double Z, double floor_vz, std::vector<double>& fz_out);

  // Carman-Kozeny permeability [m^2] of a bed of solid fraction phi and Sauter diameter d32.
  static double permeability_m2(double solid_fraction, double sauter_diameter_m);

  double layer_height_m() const { return layer_height_; }
  int columns_x() const { return nx_; }
  int columns_y() const { return ny_; }

 private:
  // Fraction of a layer [z0, z1] that is open (not inside the fins): the sawtooth's solid at
  // height z covers (1 - z / h_F) of a pitch.
  double open_fraction(double z0, double z1) const;

  double viscosity_;
  double layer_height_;
  double x0_, y0_, column_dx_, column_dy_;
  int nx_, ny_;
  bool periodic_x_, periodic_y_;
  double fin_height_;
  // Per (layer, column): sums of r^3 v_z, r^3 and r^2 (r^3 stands for the volume); grown, never shrunk.
  std::vector<double> momentum_, r3_, r2_;
  std::vector<int> cell_of_;  // the cell of each particle at the last compute
};

}  // namespace vibcon::dem
