// The one steady-state and period detector of the reduced models. After each drive period a
// model reports the period's displacement and whether its state at the period's end repeats the
// state m periods before (m = 1..4). The run is steady when
//   - the period-end state repeats: a periodic orbit of `multiple` periods, measured over its
//     last `multiple` periods (no error: the orbit is exact to the solver's tolerance); or
//   - the block-averaged mean has converged: blocks of 10 periods, the first fifth of the run
//     dropped as transient, at least 6 blocks, and the standard error of the mean below 2 % of
//     it or a fifth of the stationary threshold (core/metrics.hpp);
// and not steady when max_periods is reached first (the mean of the last four fifths is then
// reported with its block error). Every model uses the same tolerances and caps.
#pragma once
#include <functional>
#include <vector>

#include "models/model.hpp"

namespace vibcon {

struct SteadyWindow {
  int begin = 0;  // first period of the measured window
  int end = 0;    // one past the last
  double mean_m = 0.0;            // mean displacement per period
  double spread_m = 0.0;          // standard deviation of the per-period displacements
  double standard_error_m = 0.0;  // of the mean, from block means (0 for a periodic orbit)
};

class SteadyStateDetector {
 public:
  static constexpr int max_multiple = 4;
  static constexpr int block = 10;
  static constexpr int min_blocks = 6;
  static constexpr double relative_error = 0.02;

  // period_s turns the velocity tolerance into a displacement tolerance.
  SteadyStateDetector(const PredictOptions& o, double period_s);

  // Records one period. `repeats(m)` says whether the state at this period's end equals the
  // one m periods earlier; `settled_early`, when given, ends a non-periodic run at a block
  // boundary anyway (the single body confined to one valley). Returns true when the run may stop.
  bool add_period(double displacement_m, const std::function<bool(int)>& repeats,
                  const std::function<bool(int begin)>& settled_early = nullptr);

  int periods() const { return static_cast<int>(displacements_.size()); }
  int multiple() const { return multiple_; }   // 0 when no periodic orbit was found
  bool converged() const { return converged_; }
  bool steady() const { return multiple_ > 0 || converged_; }
  // The measured window of the run so far and its statistics.
  SteadyWindow window() const;

 private:
  int min_periods_;
  int max_periods_;
  double tolerance_m_;  // displacement per period below which a block error counts as converged
  std::vector<double> displacements_;
  int multiple_ = 0;
  bool converged_ = false;
};

// Mean, spread and block standard error of d[begin, end) in blocks of `block` periods.
SteadyWindow window_statistics(const std::vector<double>& d, int begin, int end, int block);

}  // namespace vibcon
