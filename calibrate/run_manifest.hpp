// Run manifests: the record, kept in the repository beside each DEM dataset, of the runs
// behind it. The raw runs (time series, checkpoints, settled beds) live in a cache outside the
// tree (core/run_cache_directory.hpp); a manifest names each run's cache key and what went into
// it (scenario and settings as their difference from the key's reference), the engine and its
// physics version, the result summary the dataset was made from, and a checksum of the run's
// time series, so that a cache rebuilt from the manifest can be checked run by run.
#pragma once
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "calibrate/campaign.hpp"

namespace vibcon::calibrate {

struct ManifestRun {
  std::string id;
  std::string key;
  nlohmann::json overrides;
  nlohmann::json key_inputs;  // run_key_json of the run
  std::string status;         // "measured", "failed" or "not run"
  // Measured runs only:
  double v_c_mm_s = 0.0;
  double v_c_stddev_mm_s = 0.0;
  int measured_periods = 0;
  int flow_state = 0;
  double wall_time_s = 0.0;
  std::uint64_t timeseries_bytes = 0;
  std::string timeseries_fnv1a64;  // text_hash_hex of timeseries.csv
};

struct RunManifest {
  std::string campaign;  // the campaign file, as given to `vibcon campaign`
  std::string dataset;   // the dataset file written from the same runs
  std::string engine;
  std::string engine_version;  // the physics version for the embedded engine
  nlohmann::json provenance;
  std::vector<ManifestRun> runs;
};

inline constexpr const char* manifest_format = "vibcon-run-manifest";
inline constexpr int manifest_format_version = 1;

// The manifest of a campaign's outcome; reads each measured run's result.json and
// timeseries.csv from the cache.
RunManifest make_run_manifest(const CampaignDesign& design, const CampaignOutcome& outcome,
                              const DemEngine& engine, const std::string& cache_dir,
                              const std::string& dataset_path);

nlohmann::json manifest_to_json(const RunManifest& m);
// InputError naming the file and the field for anything malformed.
RunManifest read_run_manifest(const std::string& path);
// True when `path` holds this manifest but for its provenance stamp (nothing to rewrite).
bool manifest_file_holds(const std::string& path, const RunManifest& m);

// One run of a manifest held against a cache.
enum class CacheMatch { Matches, Missing, Failed, Differs, NotMeasured };
const char* cache_match_name(CacheMatch m);
struct CacheCheck {
  std::string id;
  std::string key;
  CacheMatch match;
  std::string detail;  // what differs
};
std::vector<CacheCheck> check_cache(const RunManifest& m, const std::string& cache_dir);

// InputError unless the campaign file still expands to exactly the manifest's runs (ids and
// keys, in order): a changed campaign file, settings reference or physics version.
void check_campaign_matches_manifest(const CampaignDesign& design, const DemEngine& engine,
                                     const RunManifest& m, const std::string& manifest_path);

}  // namespace vibcon::calibrate
