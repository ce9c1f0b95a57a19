// One DEM run as the paper does it: prepare (generate, pour, settle, save the settled state)
// or load a settled state, then vibrate for the duration with probes, time series, VTK
// snapshots and checkpoints; or resume a vibrating run from its last checkpoint.
// Everything is validated before any file is written.
#pragma once
#include <cstdint>
#include <string>

#include <nlohmann/json.hpp>

#include "core/scenario.hpp"
#include "dem/result.hpp"
#include "dem/settings.hpp"

namespace vibcon::dem {

struct RunOptions {
  double duration_s = 1.0;             // vibration time
  std::string output_dir;
  double output_interval_s = 1e-3;     // time-series sampling, as the paper's 0.001 s
  double vtk_interval_s = 0.0;         // 0: no snapshots
  double checkpoint_interval_s = 0.05;
  int threads = 2;
  std::uint64_t seed = 1;
  bool resume = false;                 // continue output_dir/checkpoint.bin
  std::string settled_path;            // start from this settled state instead of settling
  bool quiet = false;
  bool folder_locked = false;          // the caller holds output_dir's lock (a campaign)
};

void validate(const RunOptions& o);

// Runs and returns the result (also written to output_dir/result.json).
// InputError for bad input (nothing written) or an output folder another process runs in;
// BlowUp or std::runtime_error if the run fails (the last good checkpoint is kept).
DemResult run_dem(const Scenario& s, const DemSettings& d, const RunOptions& o);

// The hash a settled state is saved under: everything but the drive and the measurement
// window (the drive is off while the bed settles, so one heap serves every A and f).
std::string preparation_hash(const Scenario& s, const DemSettings& d, std::uint64_t seed);

// File names inside the output directory.
inline constexpr const char* settled_file = "settled.bin";
inline constexpr const char* checkpoint_file = "checkpoint.bin";
inline constexpr const char* timeseries_file = "timeseries.csv";

}  // namespace vibcon::dem
