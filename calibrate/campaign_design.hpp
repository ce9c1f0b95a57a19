// Campaign files (TOML, human-written): which DEM runs make a dataset. A base scenario, the DEM
// settings and run length shared by all runs, overrides applied to every point, and groups of
// points, each either an explicit list or a seeded Latin hypercube over ranges, with the role
// its points play ("fit" or "verify"). Variables are the override names of point_overrides.hpp
// (amplitude, frequency, inclination, bed depth or particle count, fin geometry, gravity).
//
//   name = "reference"
//   base_scenario = "scenarios/paper.toml"   # data folder, or relative to this file
//   seed = 1
//   [dem]          # dem settings (dem/settings_table.cpp keys, unit in each; contact laws
//                  # normal_law = "hooke", rolling_law = "epsd", ...) and duration_s, threads, ...
//   [defaults]     # overrides for every point
//   [[group]]
//   name = "amplitude"; role = "fit"
//   points = [{amplitude_mm = 0.2}, {amplitude_mm = 0.4}]
//   [[group]]
//   name = "space"; role = "verify"; latin_hypercube = 6
//   ranges = {amplitude_mm = [0.2, 0.6], frequency_hz = [30, 60]}
//   fixed = {incline_deg = 5}
#pragma once
#include <cstdint>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "calibrate/dataset.hpp"
#include "core/scenario.hpp"
#include "dem/run.hpp"
#include "dem/settings.hpp"

namespace vibcon::calibrate {

struct CampaignPoint {
  std::string id;     // group name and index: "amplitude-03"
  Role role = Role::Fit;
  nlohmann::json overrides;  // defaults, group fixed values and the point's own
  Scenario scenario;
};

struct CampaignDesign {
  std::string name;
  std::string path;
  Scenario base;
  dem::DemSettings settings;
  dem::RunOptions run;  // duration, intervals, threads, seed; output_dir set per run
  std::vector<CampaignPoint> points;
};

// Reads, expands and validates every point (scenario and DEM settings) before any run.
// InputError naming file, table and key for bad input; an empty design is an error.
CampaignDesign read_campaign(const std::string& path);

// n samples of a Latin hypercube over [lo_k, hi_k], seeded: every variable's range is cut in n
// strata and each stratum holds one sample, at a random place within it.
std::vector<std::vector<double>> latin_hypercube(int n, const std::vector<std::pair<double, double>>& ranges,
                                                 std::uint64_t seed);

}  // namespace vibcon::calibrate
