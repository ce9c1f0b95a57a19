// The DEM engines a campaign can run its points with: the embedded DEM (dem/) or LIGGGHTS
// (dem/liggghts/, through mpirun). An engine is its runner plus what the campaign's cache needs
// to know of it: a name and version for the cache keys and the provenance, and where a run
// leaves the settled bed that runs differing only in the drive start from.
#pragma once
#include <cstdint>
#include <functional>
#include <string>

#include <nlohmann/json.hpp>

#include "core/scenario.hpp"
#include "dem/result.hpp"
#include "dem/run.hpp"
#include "dem/settings.hpp"

namespace vibcon::calibrate {

// One DEM run into o.output_dir, writing result.json there; injectable so that tests can count
// and interrupt runs.
using DemRunner = std::function<dem::DemResult(const Scenario&, const dem::DemSettings&, const dem::RunOptions&)>;

struct DemEngine {
  std::string name;     // "embedded" or "liggghts"
  std::string version;  // the engine's own: vibcon's for the embedded DEM, LIGGGHTS' ("LIGGGHTS-PUBLIC 3.8.0")
  nlohmann::json run_settings = nlohmann::json::object();  // what does not change results (MPI ranks)
  DemRunner run;
  // The settled bed a run that settled its own leaves in its folder (a file or a folder), and
  // the name it is shared under in <cache>/settled/; a run given RunOptions::settled_path
  // starts from it.
  std::string settled_state;
  std::function<std::string(const Scenario&, const dem::DemSettings&, std::uint64_t seed)> settled_name;
};

using dem::embedded_engine_name;
using dem::liggghts_engine_name;

// InputError unless name is one of the engines above.
void check_engine_name(const std::string& name);

// The embedded DEM with an injectable runner (dem::run_dem by default).
DemEngine embedded_engine(DemRunner runner = nullptr);

// LIGGGHTS with `ranks` MPI ranks (dem::liggghts::run_in_folder): finds liggghts and mpirun
// and asks LIGGGHTS its version (std::runtime_error naming the Debian packages when missing).
DemEngine liggghts_engine(int ranks);

// InputError for a point the engine cannot run (LIGGGHTS: a periodic cell, own-spin rolling, a
// heap the hopper cannot hold), naming the point; needs no engine installed.
void check_point_for_engine(const std::string& engine, const std::string& point_id, const Scenario& s,
                            const dem::DemSettings& d, const dem::RunOptions& o);

}  // namespace vibcon::calibrate
