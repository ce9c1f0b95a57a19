// Writing model results: Prediction as JSON, series as CSV with provenance comment lines.
#pragma once
#include <string>

#include <nlohmann/json.hpp>

#include "core/scenario.hpp"
#include "models/model.hpp"

namespace vibcon::cli {

nlohmann::json prediction_to_json(const Prediction& p);
// CSV with "# key: value" provenance lines first; written atomically.
void write_series_csv(const std::string& path, const Series& series, const Scenario& s);

}  // namespace vibcon::cli
