// Writing model series as CSV with provenance comment lines (the JSON form of a result is
// models/prediction_json.hpp).
#pragma once
#include <string>

#include "core/scenario.hpp"
#include "models/model.hpp"

namespace vibcon::cli {

// CSV with "# key: value" provenance lines first; written atomically.
void write_series_csv(const std::string& path, const Series& series, const Scenario& s);

}  // namespace vibcon::cli
