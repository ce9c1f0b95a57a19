// The statistics of a run's per-period conveying velocity, as both DEM engines measure it.
#pragma once
#include <cstddef>
#include <vector>

namespace vibcon::dem {

// v_c over the measured periods: the first `transient` periods are skipped, the spread is the
// sample standard deviation. Both engines measure through it.
struct PeriodStats {
  std::size_t periods = 0;  // measured (after the transient)
  double mean_m_s = 0.0, stddev_m_s = 0.0, min_m_s = 0.0, max_m_s = 0.0;
};
PeriodStats period_stats(const std::vector<double>& period_vc_m_s, int transient);

}  // namespace vibcon::dem
