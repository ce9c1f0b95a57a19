// The shared steady-state detector.
#include "models/steady_state.hpp"

#include <algorithm>
#include <cmath>

#include "core/input_error.hpp"
#include "core/metrics.hpp"

namespace vibcon {

SteadyWindow window_statistics(const std::vector<double>& d, int begin, int end, int block) {
  SteadyWindow w;
  w.begin = begin;
  w.end = end;
  const int n = end - begin;
  if (n <= 0) return w;
  for (int i = begin; i < end; ++i) w.mean_m += d[i];
  w.mean_m /= n;
  for (int i = begin; i < end; ++i) w.spread_m += (d[i] - w.mean_m) * (d[i] - w.mean_m);
  w.spread_m = n > 1 ? std::sqrt(w.spread_m / (n - 1)) : 0.0;
  const int blocks = n / block;
  if (blocks >= 2) {
    double var = 0.0;
    for (int b = 0; b < blocks; ++b) {
      double m = 0.0;
      for (int i = begin + b * block; i < begin + (b + 1) * block; ++i) m += d[i];
      m /= block;
      var += (m - w.mean_m) * (m - w.mean_m);
    }
    w.standard_error_m = std::sqrt(var / (blocks - 1) / blocks);
  } else if (n > 1) {
    w.standard_error_m = w.spread_m / std::sqrt(static_cast<double>(n));
  }
  return w;
}

SteadyStateDetector::SteadyStateDetector(const PredictOptions& o, double period_s)
    : min_periods_(o.min_periods),
      max_periods_(o.max_periods),
      tolerance_m_(0.2 * stationary_velocity_m_s * period_s) {
  if (o.max_periods < o.min_periods || o.min_periods < 1)
    throw InputError("max_periods must be >= min_periods >= 1");
}

bool SteadyStateDetector::add_period(double displacement_m, const std::function<bool(int)>& repeats,
                                     const std::function<bool(int)>& settled_early) {
  displacements_.push_back(displacement_m);
  const int done = periods();
  if (done < min_periods_) return done >= max_periods_;
  for (int m = 1; m <= max_multiple; ++m)
    if (done >= m + min_periods_ - 1 && repeats(m)) {
      multiple_ = m;
      return true;
    }
  if (done % block == 0 && done >= block * min_blocks) {
    const int begin = (done / 5 / block) * block;
    if (settled_early && settled_early(begin)) {
      converged_ = true;
      return true;
    }
    const SteadyWindow w = window_statistics(displacements_, begin, done, block);
    if (w.standard_error_m <= std::max(relative_error * std::abs(w.mean_m), tolerance_m_)) {
      converged_ = true;
      return true;
    }
  }
  return done >= max_periods_;
}

SteadyWindow SteadyStateDetector::window() const {
  const int n = periods();
  if (multiple_ > 0) {
    SteadyWindow w = window_statistics(displacements_, n - multiple_, n, block);
    w.standard_error_m = 0.0;
    return w;
  }
  return window_statistics(displacements_, (n / 5 / block) * block, n, block);
}

}  // namespace vibcon
