// Verlet pair list from linked cells. Each build wraps periodic positions, drops removed
// particles, sorts the particles by cell (neighbours sit close in memory), lists every pair
// closer than r_i + r_j + skin once (i < j, each row sorted by j: the canonical contact order)
// and carries the tangential and rolling history of every live contact over by particle id.
// The list keeps its working buffers from one build to the next: a thrown bed rebuilds every
// few steps, and buffers allocated afresh each time (a cell grid over the bed's bounding box,
// the reordered particle arrays) went to the kernel and back at every rebuild.
#pragma once
#include <cmath>
#include <cstdint>
#include <vector>

#include "dem/particles.hpp"
#include "dem/vec3.hpp"

namespace vibcon::dem {

// The simulation box for cell binning and minimum images. Non-periodic axes are bounded by
// the particles themselves.
struct PeriodicBox {
  bool periodic_x = false, periodic_y = false;
  double lo_x = 0.0, length_x = 0.0;
  double lo_y = 0.0, length_y = 0.0;
  // Minimum-image separation across the periodic directions.
  void nearest_image(double& dx, double& dy) const {
    if (periodic_x) dx -= length_x * std::round(dx / length_x);
    if (periodic_y) dy -= length_y * std::round(dy / length_y);
  }
};

class PairList {
 public:
  // Rebuilds the list; keep (optional, one flag per particle) removes particles first.
  void build(Particles& p, const PeriodicBox& box, double skin_m,
             const std::vector<char>* keep = nullptr);

  std::size_t pair_count() const { return partner.size(); }

  // Row i: pairs offset[i] .. offset[i+1]-1 with partners partner[c] > i.
  std::vector<std::int32_t> offset, partner;
  // Tangential displacement of each pair's contact, as seen from its row particle i, and its
  // rolling history (the rolling law's; zero for a law without one), carried alike.
  std::vector<V3> xi;
  std::vector<V3> rolling;
  // Transposed rows: the pairs in which particle k is the partner, in increasing i.
  std::vector<std::int32_t> t_offset, t_pair, t_row;
  std::uint64_t builds = 0;

  // A live contact's history between builds, keyed by the particles' ids.
  struct SavedContact {
    std::uint64_t key;  // (smaller id << 32) | larger id
    V3 xi;              // as seen from the smaller id
    V3 rolling;         // as seen from the smaller id
  };

 private:
  void save_history(const Particles& p);

  // Scratch of build(): its contents mean nothing between builds, only its capacity is kept.
  std::vector<SavedContact> saved_;
  std::vector<std::int32_t> cell_of_, cell_start_, order_, row_, fill_;
  ReorderScratch reorder_;
};

}  // namespace vibcon::dem
