// Options that choose a reduced model and its parameters: --model, --calibration FILE (default:
// the model's shipped calibration, when there is one), --param name=value on top.
#pragma once
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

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

}  // namespace vibcon::cli
