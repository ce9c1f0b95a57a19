// Options that choose a reduced model and its parameters: --model, --calibration FILE (default:
// the model's shipped calibration, when there is one), --param name=value on top.
#pragma once
#include <optional>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include "core/calibrated_range.hpp"
#include "models/model.hpp"

namespace vibcon::cli {

struct ModelOptions {
  std::string model = "single-body";
  std::vector<std::string> params;  // "name=value"
  std::string calibration;          // empty: the shipped one if any; "none": the model's defaults
};

void add_model_options(CLI::App& cmd, ModelOptions& opts);
// The chosen model; InputError for an unknown name.
const Model& chosen_model(const ModelOptions& opts);
// The calibration's values (see ModelOptions::calibration), then the --param overrides, checked
// against the model's declared parameters.
ParameterValues chosen_parameters(const ModelOptions& opts, const Model& model);
// Where chosen_parameters took its starting values: a calibration file, or "model defaults".
std::string chosen_calibration(const ModelOptions& opts, const Model& model);
// The calibrated range of that calibration; none for the model defaults or a file that records
// no range.
std::optional<CalibratedRange> chosen_calibrated_range(const ModelOptions& opts, const Model& model);
// "calibrated_range": {"inside", "outside": [...]} for a result file; null without a range.
nlohmann::json calibrated_range_report(const std::optional<CalibratedRange>& range, const Scenario& s);
// One line for a person: inside the range, or which quantities leave it; empty without a range.
std::string calibrated_range_line(const std::optional<CalibratedRange>& range, const Scenario& s,
                                  const std::string& calibration_label);

}  // namespace vibcon::cli
