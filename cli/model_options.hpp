// Options that choose a reduced model and its parameters: --model, --param name=value.
#pragma once
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "models/model.hpp"

namespace vibcon::cli {

struct ModelOptions {
  std::string model = "single-body";
  std::vector<std::string> params;  // "name=value"
};

void add_model_options(CLI::App& cmd, ModelOptions& opts);
// The chosen model; InputError for an unknown name.
const Model& chosen_model(const ModelOptions& opts);
// Parsed and checked against the model's declared parameters.
ParameterValues chosen_parameters(const ModelOptions& opts, const Model& model);

}  // namespace vibcon::cli
