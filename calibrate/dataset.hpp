// Calibration datasets: points with a scenario (a base scenario plus named overrides) and what
// was observed there: v_c with its period-to-period spread, a conveying rate R_c, and/or the
// flow state (one state, or the set of states allowed, for thresholds seen from one side). Each
// point comes from "dem" or "experiment", carries a weight, and a role: "fit" points calibrate,
// "verify" points are held out for `vibcon verify`.
//
// File format (JSON, "format": "vibcon-dataset", "version": 1), see docs/calibration-and-verification.md.
#pragma once
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/metrics.hpp"
#include "core/scenario.hpp"

namespace vibcon::calibrate {

inline constexpr int dataset_format_version = 1;

enum class Source { Dem, Experiment };
enum class Role { Fit, Verify };

struct DataPoint {
  std::string id;
  Source source = Source::Dem;
  Role role = Role::Fit;
  nlohmann::json overrides = nlohmann::json::object();
  Scenario scenario;  // base + overrides, validated
  // v_c observed directly (DEM) or through R_c = v_c W h / V_tot (experiment); SI.
  std::optional<double> velocity_m_s;
  double velocity_sigma_m_s = 0.0;   // uncertainty of the mean used for the weight
  double velocity_spread_m_s = 0.0;  // period-to-period standard deviation (as reported)
  int periods = 0;                   // periods behind the mean (0: spread is already a sigma)
  std::optional<double> rate_per_s;  // R_c as given, for the report
  std::vector<FlowState> allowed_states;  // empty: no state observation
  double weight = 1.0;
  double dem_wall_time_s = 0.0;      // for the DEM/model time ratio (0: unknown)
  std::string note;
};

struct FailedRun {
  std::string id;
  nlohmann::json overrides;
  std::string message;
};

struct Dataset {
  std::string name;
  std::string path;                  // file it was read from
  std::string hash;                  // of its points and base scenario, for provenance
  Scenario base;
  std::vector<DataPoint> points;
  std::vector<FailedRun> failed;     // DEM runs that blew up: listed as left out
  nlohmann::json provenance;         // as written by whoever made it
};

const char* source_name(Source s);
const char* role_name(Role r);

// Reads and checks the whole file; InputError naming the file, the point and the field for a
// missing or bad field. Every point's scenario is built here, before any work.
Dataset read_dataset(const std::string& path);
Dataset parse_dataset(const nlohmann::json& j, const std::string& origin);

// The JSON of a dataset, readable back by parse_dataset; base scenario embedded as TOML text.
nlohmann::json dataset_to_json(const Dataset& d);

// The hash of a dataset's JSON without its provenance: the same runs give the same hash
// whenever and wherever the dataset is made (Dataset::hash, recorded by a calibration).
std::string dataset_content_hash(const nlohmann::json& j);

// Whether the file at path is the dataset j but for the stamp of its making (the provenance's
// created_utc, commit and command), so that remaking a dataset from the same runs can leave
// the file, and that stamp, as it is.
bool dataset_file_holds(const std::string& path, const nlohmann::json& j);

// The DEM engine behind a campaign's dataset, as the campaign recorded it in the provenance:
// "liggghts LIGGGHTS-PUBLIC 3.8.0", "embedded 0.1.0"; "embedded" for a campaign's dataset that
// does not say (written before there was a second engine); "" for any other dataset (the
// paper's facts, hand-written data).
std::string dataset_dem_engine(const Dataset& d);

// sigma of the mean from the period spread: spread / sqrt(periods) (spread itself if periods is 0).
double mean_sigma(double spread, int periods);

// The v_c that gives conveying rate R_c in scenario s (core's relation, linear in State 3).
double velocity_for_rate(double rate_per_s, const Scenario& s);

}  // namespace vibcon::calibrate
