// The per-period statistics of v_c.
#include "dem/period_stats.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace vibcon::dem {

PeriodStats period_stats(const std::vector<double>& vc, int transient) {
  PeriodStats st;
  const std::size_t skip = std::min<std::size_t>(static_cast<std::size_t>(std::max(transient, 0)), vc.size());
  st.periods = vc.size() - skip;
  if (st.periods == 0) return st;
  st.min_m_s = *std::min_element(vc.begin() + static_cast<std::ptrdiff_t>(skip), vc.end());
  st.max_m_s = *std::max_element(vc.begin() + static_cast<std::ptrdiff_t>(skip), vc.end());
  st.mean_m_s = std::accumulate(vc.begin() + static_cast<std::ptrdiff_t>(skip), vc.end(), 0.0) /
                static_cast<double>(st.periods);
  double var = 0.0;
  for (std::size_t k = skip; k < vc.size(); ++k) var += (vc[k] - st.mean_m_s) * (vc[k] - st.mean_m_s);
  st.stddev_m_s = st.periods > 1 ? std::sqrt(var / static_cast<double>(st.periods - 1)) : 0.0;
  return st;
}

}  // namespace vibcon::dem
