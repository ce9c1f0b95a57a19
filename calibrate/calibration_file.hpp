// Calibration files (JSON, "format": "vibcon-calibration", "version": 1): the fitted values of
// a model's parameters with their uncertainty, correlations, residual table and fit settings,
// the calibrated range (the box of operating points the fit's data spans), and provenance
// (dataset and its hash, tool version and commit, date, seed, command). The
// shipped one of each model lives at data/calibrations/<model>.json; predict, sweep and
// optimize start from it.
#pragma once
#include <optional>
#include <string>

#include <nlohmann/json.hpp>

#include "calibrate/uncertainty.hpp"
#include "core/calibrated_range.hpp"

namespace vibcon::calibrate {

inline constexpr int calibration_format_version = 1;

struct CalibrationContext {
  const Dataset* dataset;
  std::vector<std::string> left_out;  // "id: why" for points the fit could not use
  FitSettings settings;
};

nlohmann::json calibration_to_json(const FitProblem& problem, const FitResult& result,
                                   const FitReport& report, const CalibrationContext& context);

struct Calibration {
  std::string model;
  std::string path;
  std::string label;  // for reports and provenance: the path, or "shipped calibrations/<model>.json"
  ParameterValues parameters;
  // The operating points the fit saw (absent from files written before it was recorded).
  std::optional<CalibratedRange> range;
};

// A model's parameter values as JSON: switches as false / true, the others as numbers.
nlohmann::json parameters_to_json(const Model& model, const ParameterValues& values);
// Read back, taking a switch as a boolean or as 0 / 1 (files written before switches were
// booleans); InputError naming `where` and the parameter for anything else. Not resolved.
ParameterValues parameters_from_json(const Model& model, const nlohmann::json& j, const std::string& where);

nlohmann::json calibrated_range_to_json(const CalibratedRange& r);
// InputError naming `where` for a malformed range.
CalibratedRange calibrated_range_from_json(const nlohmann::json& j, const std::string& where);

// Reads a calibration; InputError when it is malformed, of another model, or holds a parameter
// the model does not declare or a value outside its bounds.
Calibration read_calibration(const std::string& path, const Model& model);

// data/calibrations/<model>.json
std::string shipped_calibration_path(const std::string& model_name);
// The shipped calibration of the model when there is one.
std::optional<Calibration> shipped_calibration(const Model& model);

}  // namespace vibcon::calibrate
