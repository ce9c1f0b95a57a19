// What `vibcon report` is made from besides the predictions: the DEM run given to check the
// design (read and compared with the design before any work), the error band of the predictor
// from the shipped verification record, and the axes through the design.
#pragma once
#include <filesystem>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "cli/model_options.hpp"
#include "dem/result.hpp"
#include "models/sweep.hpp"

namespace vibcon::cli {

struct DemCheck {
  std::filesystem::path dir;
  dem::DemResult result;
  std::vector<std::string> other_fields;  // scenario fields outside the design where the run differs
  std::vector<std::filesystem::path> snapshots;  // particle VTK files, in time order
};

// InputError naming --dem when the folder holds no finished run, or when the run is of another
// design (drive, fins, inclination or gravity differ: those fields are named).
DemCheck read_dem_check(const std::string& dir, const Scenario& s);

// How far the predictor was from held-out DEM runs, in the verification record's Gamma band
// that holds the design's Gamma (or over all points when the record has no bands).
struct ErrorBand {
  bool applies = false;
  std::string why_not;  // when it does not: the record has no line, or other parameters are in use
  double median_mm_s = 0.0, worst_mm_s = 0.0, state_agreement = 0.0;
  int points = 0;
  std::string gamma_text;  // "Gamma 0-4", "Gamma >= 4" or "all Gamma"
  std::string calibration;  // as the record names it
  nlohmann::json rows = nlohmann::json::array();  // the record's points for the parity plot
};

ErrorBand error_band(const ModelOptions& options, const Model& model, const ModelChoice& choice, double gamma);

// The design variable's values through the design: x (1 +- span) for the positive ones,
// +- 10 span degrees for the inclination; values the scenario refuses are left out and
// counted in `left_out`.
// One number through printf's `format` ("%.3f"), for the page's text.
std::string formatted(const char* format, double v);

SweepAxis axis_through(const Scenario& s, const std::string& var, double span, int points, int& left_out);

}  // namespace vibcon::cli
