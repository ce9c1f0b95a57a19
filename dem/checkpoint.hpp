// Checkpoints: the complete DEM state (particles, pair list with contact history, wall
// history, clock, counters) plus an opaque block of the run's own state (probes, schedule,
// time series), written atomically. Loading it and stepping on reproduces the uninterrupted
// run bit for bit.
#pragma once
#include <string>

namespace vibcon::dem {

class DemSystem;

// Writes `path` atomically. `kind` names the state ("settled" or "vibrating"); `hash` names
// the set-up it belongs to, checked on loading.
void save_checkpoint(const std::string& path, const DemSystem& sys, const std::string& kind,
                     const std::string& hash, const std::string& run_state);

struct CheckpointInfo {
  std::string kind;
  std::string hash;
  std::string run_state;
};

// Reads `path` into sys (built for the same scenario and settings). InputError when the file
// is missing or corrupt, is not of `expected_kind`, or carries another hash or time step.
CheckpointInfo load_checkpoint(const std::string& path, DemSystem& sys,
                               const std::string& expected_kind, const std::string& expected_hash);

}  // namespace vibcon::dem
