// Reading a LIGGGHTS case back into the embedded engine's outputs: the time series with the
// same columns (dem/probes.hpp) and the same result type (dem/result.hpp), so that whatever
// reads one engine's results reads the other's.
#pragma once
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "dem/result.hpp"

namespace vibcon::dem::liggghts {

struct DumpRow {
  std::int64_t id = 0;
  double x = 0, y = 0, z = 0, vx = 0, vy = 0, vz = 0, fx = 0, fy = 0, fz = 0;
  double wx = 0, wy = 0, wz = 0, radius = 0, mass = 0, contacts = 0;
};
struct Frame {
  std::int64_t step = 0;
  std::vector<DumpRow> rows;
};
// One dump file; std::runtime_error naming the file and line when it is malformed.
Frame read_dump(const std::filesystem::path& file);

// What the result needs from the LIGGGHTS log.
struct LogFacts {
  double loop_time_s = 0.0;      // of the last run command (the vibration)
  std::int64_t loop_steps = -1;  // -1: no completed run in the log
  int ranks = 0;
  double settle_time_s = 0.0, settle_ke_ratio = 0.0;
  bool unsettled = false;  // the heap missed the settling criterion, and the deck stopped
  double memory_per_rank_mb = 0.0;
  std::string version;  // "LIGGGHTS-PUBLIC 3.8.0", from the banner; "" when absent
};
LogFacts read_log(const std::filesystem::path& file);

// The version in LIGGGHTS' banner line "LIGGGHTS (Version LIGGGHTS-PUBLIC 3.8.0, compiled ...)";
// "" when the text holds no banner.
std::string version_from_banner(const std::string& text);

// Reads the case folder after its run, writes timeseries.csv and result.json there (and, when
// the case settled its own heap, settled/heap.json, which makes settled/ a settled state other
// drives can start from), and returns the result. std::runtime_error when the output is
// missing, incomplete or malformed.
DemResult read_case(const std::filesystem::path& case_dir);

}  // namespace vibcon::dem::liggghts
