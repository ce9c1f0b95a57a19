// What the run measures: the sampled time series (trough X and V, v_p of eq. (11) as the mean
// particle x-velocity relative to the trough, F_px, kinetic energy, discharged mass, v_p of
// three layers by height) and v_c of eq. (12) per drive period, from the mean particle
// displacement relative to the trough over the period (the exact time integral of v_p).
#pragma once
#include <array>
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "dem/period_stats.hpp"

namespace vibcon::dem {

class DemSystem;
class ByteWriter;
class ByteReader;

// One row of the time series, in SI units; the CSV header names each with its unit.
struct Sample {
  static constexpr int columns = 14;
  std::array<double, columns> v{};
};
const std::array<const char*, Sample::columns>& sample_column_names();
// The time series as CSV (header of column names, full precision), written atomically: the
// one format both DEM engines leave in a run folder.
void write_timeseries_csv(const std::filesystem::path& path, const std::vector<Sample>& rows);

class Probes {
 public:
  // initial_count: particles at the start of vibration (ids 0 .. count-1).
  Probes(std::size_t initial_count, double period_s, int transient_periods);

  // Called after every step: closes a period when the clock passes its end.
  void after_step(const DemSystem& sys) {
    if (time_of(sys) >= next_boundary_) close_period(sys);
  }
  // Starts the first period at the current state (t = 0 of vibration).
  void start(const DemSystem& sys);
  Sample sample(const DemSystem& sys) const;

  const std::vector<double>& period_vc() const { return period_vc_; }
  // Statistics over the periods after the transient ones.
  PeriodStats measured() const;
  double last_period_vc() const { return period_vc_.empty() ? 0.0 : period_vc_.back(); }
  double running_vc() const { return measured().mean_m_s; }

  void save(ByteWriter& w) const;
  void load(ByteReader& r);

 private:
  static double time_of(const DemSystem& sys);
  void close_period(const DemSystem& sys);
  void mark(const DemSystem& sys);

  double period_s_;
  int transient_;
  double next_boundary_ = 0.0;
  std::int64_t period_index_ = 0;
  double start_time_ = 0.0, start_trough_x_ = 0.0;
  std::vector<double> start_x_;  // unwrapped x of each particle id at the period start
  std::vector<double> period_vc_;
};

}  // namespace vibcon::dem
