// Linked-cell pair search with cell sorting and history transfer.
#include "dem/pair_list.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace vibcon::dem {

namespace {

using SavedContact = PairList::SavedContact;

std::uint64_t pair_key(std::int32_t a, std::int32_t b) {
  const auto lo = static_cast<std::uint64_t>(std::min(a, b));
  const auto hi = static_cast<std::uint64_t>(std::max(a, b));
  return (lo << 32) | hi;
}

// Moves x into [lo, lo + length) and counts the wraps.
inline void wrap(double& x, double lo, double length, std::int32_t* image) {
  while (x >= lo + length) {
    x -= length;
    if (image) ++*image;
  }
  while (x < lo) {
    x += length;
    if (image) --*image;
  }
}

}  // namespace

void PairList::save_history(const Particles& p) {
  saved_.clear();
  if (offset.size() != p.size() + 1) return;
  for (std::size_t i = 0; i < p.size(); ++i) {
    for (std::int32_t c = offset[i]; c < offset[i + 1]; ++c) {
      const V3 h = xi[c];
      const V3 r = rolling.size() == xi.size() ? rolling[c] : V3{};
      if (h.x == 0.0 && h.y == 0.0 && h.z == 0.0 && r.x == 0.0 && r.y == 0.0 && r.z == 0.0) continue;
      const std::int32_t a = p.id[i], b = p.id[partner[c]];
      saved_.push_back({pair_key(a, b), a < b ? h : -h, a < b ? r : -r});
    }
  }
  std::sort(saved_.begin(), saved_.end(),
            [](const SavedContact& l, const SavedContact& r) { return l.key < r.key; });
}

void PairList::build(Particles& p, const PeriodicBox& box, double skin_m,
                     const std::vector<char>* keep) {
  save_history(p);
  const std::vector<SavedContact>& saved = saved_;
  if (keep) p.compact(*keep);
  const std::size_t n = p.size();
  double r_max = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    if (box.periodic_x) wrap(p.x[i], box.lo_x, box.length_x, &p.image_x[i]);
    if (box.periodic_y) wrap(p.y[i], box.lo_y, box.length_y, nullptr);
    r_max = std::max(r_max, p.radius[i]);
  }
  const double cutoff = 2.0 * r_max + skin_m;

  // Grid over the particles' bounding box (the whole period on periodic axes).
  double lo[3] = {1e300, 1e300, 1e300}, hi[3] = {-1e300, -1e300, -1e300};
  for (std::size_t i = 0; i < n; ++i) {
    const double q[3] = {p.x[i], p.y[i], p.z[i]};
    for (int a = 0; a < 3; ++a) {
      lo[a] = std::min(lo[a], q[a]);
      hi[a] = std::max(hi[a], q[a]);
    }
  }
  long cells[3];
  double size[3];
  for (int a = 0; a < 3; ++a) {
    const bool per = (a == 0 && box.periodic_x) || (a == 1 && box.periodic_y);
    if (per) {
      lo[a] = a == 0 ? box.lo_x : box.lo_y;
      const double len = a == 0 ? box.length_x : box.length_y;
      cells[a] = std::max(1L, static_cast<long>(std::floor(len / cutoff)));
      size[a] = len / static_cast<double>(cells[a]);
    } else {
      size[a] = cutoff;
      cells[a] = n ? static_cast<long>((hi[a] - lo[a]) / cutoff) + 1 : 1;
    }
  }
  // A bed spread far along the trough could ask for a huge sparse grid: coarsen it (bigger
  // cells stay correct, only slower to search).
  while (cells[0] * cells[1] * cells[2] > (1L << 24)) {
    for (int a = 0; a < 3; ++a) {
      const bool per = (a == 0 && box.periodic_x) || (a == 1 && box.periodic_y);
      if (per) continue;
      size[a] *= 2.0;
      cells[a] = static_cast<long>((hi[a] - lo[a]) / size[a]) + 1;
    }
  }
  const bool periodic[3] = {box.periodic_x, box.periodic_y, false};
  for (int a = 0; a < 2; ++a)
    if (periodic[a] && cells[a] < 3)
      throw std::logic_error("periodic cell shorter than three neighbour cutoffs");

  auto cell_coord = [&](double v, int a) {
    long c = static_cast<long>((v - lo[a]) / size[a]);
    return std::clamp(c, 0L, cells[a] - 1);
  };
  const long total = cells[0] * cells[1] * cells[2];
  std::vector<std::int32_t>& cell_of = cell_of_;
  std::vector<std::int32_t>& start = cell_start_;
  cell_of.resize(n);
  // A bed thrown higher at every period asks for a slightly larger grid at every rebuild:
  // growing by doubling keeps it from being allocated and faulted in afresh each time.
  const auto cells_needed = static_cast<std::size_t>(total + 1);
  if (start.capacity() < cells_needed) start.reserve(std::max(cells_needed, 2 * start.capacity()));
  start.assign(cells_needed, 0);
  for (std::size_t i = 0; i < n; ++i) {
    const long c = (cell_coord(p.z[i], 2) * cells[1] + cell_coord(p.y[i], 1)) * cells[0] +
                   cell_coord(p.x[i], 0);
    cell_of[i] = static_cast<std::int32_t>(c);
    ++start[c];
  }
  // start[c]: the end of cell c in the sorted order, then, counting down, its first place.
  for (long c = 0; c < total; ++c) start[c + 1] += start[c];
  // Counting sort by cell, filled from the last particle down: stable (equal cells keep their
  // order, so the sort is reproducible) without a second array as large as the grid.
  std::vector<std::int32_t>& order = order_;
  order.resize(n);
  for (std::size_t i = n; i-- > 0;) order[--start[cell_of[i]]] = static_cast<std::int32_t>(i);
  start[total] = static_cast<std::int32_t>(n);
  p.permute(order, reorder_);
  for (std::size_t i = 0; i < n; ++i) {
    p.ref_x[i] = p.x[i];
    p.ref_y[i] = p.y[i];
    p.ref_z[i] = p.z[i];
  }

  offset.assign(n + 1, 0);
  partner.clear();
  std::vector<std::int32_t>& row = row_;
  for (std::size_t i = 0; i < n; ++i) {
    row.clear();
    const long c[3] = {cell_coord(p.x[i], 0), cell_coord(p.y[i], 1), cell_coord(p.z[i], 2)};
    for (long dz = -1; dz <= 1; ++dz) {
      const long cz = c[2] + dz;
      if (cz < 0 || cz >= cells[2]) continue;
      for (long dy = -1; dy <= 1; ++dy) {
        long cy = c[1] + dy;
        if (periodic[1]) cy = (cy + cells[1]) % cells[1];
        else if (cy < 0 || cy >= cells[1]) continue;
        for (long dx = -1; dx <= 1; ++dx) {
          long cx = c[0] + dx;
          if (periodic[0]) cx = (cx + cells[0]) % cells[0];
          else if (cx < 0 || cx >= cells[0]) continue;
          const long cell = (cz * cells[1] + cy) * cells[0] + cx;
          for (std::int32_t j = start[cell]; j < start[cell + 1]; ++j) {
            if (j <= static_cast<std::int32_t>(i)) continue;
            double ddx = p.x[i] - p.x[j], ddy = p.y[i] - p.y[j];
            const double ddz = p.z[i] - p.z[j];
            if (periodic[0]) ddx -= box.length_x * std::round(ddx / box.length_x);
            if (periodic[1]) ddy -= box.length_y * std::round(ddy / box.length_y);
            const double reach = p.radius[i] + p.radius[j] + skin_m;
            if (ddx * ddx + ddy * ddy + ddz * ddz < reach * reach) row.push_back(j);
          }
        }
      }
    }
    std::sort(row.begin(), row.end());
    partner.insert(partner.end(), row.begin(), row.end());
    offset[i + 1] = static_cast<std::int32_t>(partner.size());
  }

  // Restore the history of contacts that were live before the build.
  xi.assign(partner.size(), V3{});
  rolling.assign(partner.size(), V3{});
  if (!saved.empty()) {
    for (std::size_t i = 0; i < n; ++i) {
      for (std::int32_t c = offset[i]; c < offset[i + 1]; ++c) {
        const std::int32_t a = p.id[i], b = p.id[partner[c]];
        const std::uint64_t key = pair_key(a, b);
        auto it = std::lower_bound(saved.begin(), saved.end(), key,
                                   [](const SavedContact& s, std::uint64_t k) { return s.key < k; });
        if (it != saved.end() && it->key == key) {
          xi[c] = a < b ? it->xi : -it->xi;
          rolling[c] = a < b ? it->rolling : -it->rolling;
        }
      }
    }
  }

  // Transpose: for each particle, the pairs in which it is the partner, by increasing row.
  t_offset.assign(n + 1, 0);
  for (std::int32_t j : partner) ++t_offset[j + 1];
  for (std::size_t k = 0; k < n; ++k) t_offset[k + 1] += t_offset[k];
  t_pair.resize(partner.size());
  t_row.resize(partner.size());
  std::vector<std::int32_t>& fill = fill_;
  fill.assign(t_offset.begin(), t_offset.end() - 1);
  for (std::size_t i = 0; i < n; ++i) {
    for (std::int32_t c = offset[i]; c < offset[i + 1]; ++c) {
      const std::int32_t slot = fill[partner[c]]++;
      t_pair[slot] = c;
      t_row[slot] = static_cast<std::int32_t>(i);
    }
  }
  ++builds;
}

}  // namespace vibcon::dem
