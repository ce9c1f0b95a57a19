// Running a campaign: every point of the design through a DEM engine (dem_engine.hpp), each
// run cached in its own folder under the cache directory, named by a hash of its scenario, DEM
// settings, run options and engine (name and physics version; calibrate/run_key.hpp). Restarting a campaign redoes no finished run (its result.json is read
// back), resumes the run that was in progress from its checkpoint, and leaves recorded failures
// alone unless asked to retry them. Settled beds are shared: runs that differ only in the drive
// start from the same settled state. A run that blows up is recorded as failed with its
// message and the campaign goes on. The result is a dataset (dataset.hpp).
#pragma once
#include <functional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "calibrate/campaign_design.hpp"
#include "calibrate/dataset.hpp"
#include "calibrate/dem_engine.hpp"

namespace vibcon::calibrate {

enum class RunStatus { Cached, Resumed, Ran, Failed, PreviouslyFailed, NotRun };
const char* run_status_name(RunStatus s);

struct RunRecord {
  std::string id;
  std::string cache_key;
  RunStatus status;
  double wall_time_s;  // DEM wall time of the run (from its result), 0 when failed
  std::string message; // failure message
};

struct CampaignSettings {
  std::string cache_dir;  // empty: the user's run cache (core/run_cache_directory.hpp)
  bool retry_failed = false;
  bool cached_only = false;  // run nothing: the dataset of the runs finished so far
  bool quiet = false;
  // Called after each run with (runs done, runs total, record): progress display.
  std::function<void(size_t, size_t, const RunRecord&)> on_run;
};

// The cache folder name of a point run by the engine.
std::string cache_key(const CampaignDesign& design, const CampaignPoint& point, const DemEngine& engine);

struct CampaignOutcome {
  Dataset dataset;
  std::vector<RunRecord> runs;
};

// InputError, before anything is written, for a point the engine cannot run.
CampaignOutcome run_campaign(const CampaignDesign& design, const CampaignSettings& settings,
                             const DemEngine& engine);

// A dataset point from a DEM result JSON (v_c, spread over measured periods, state, time).
DataPoint point_from_result(const CampaignPoint& p, const dem::DemResult& result);

}  // namespace vibcon::calibrate
