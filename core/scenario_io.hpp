// Scenario files (TOML, human-written, the unit in every key) and the JSON echo of a scenario
// that result files carry as provenance.
#pragma once
#include <string>

#include <nlohmann/json.hpp>

#include "core/scenario.hpp"

namespace vibcon {

// Reads and validates a scenario file. Keys absent from the file keep the paper's values.
Scenario read_scenario_file(const std::string& path);
// Same, from TOML text (tests, embedded presets); `origin` names it in messages.
Scenario read_scenario_text(const std::string& text, const std::string& origin);

// The scenario with every field in file units (mm, deg, ...), as result files record it.
nlohmann::json scenario_to_json(const Scenario& s);
// The same scenario in the TOML file format, readable back by read_scenario_file.
std::string scenario_to_toml(const Scenario& s);

// Stable 16-hex-digit hash of the scenario's physical content (not its name or source), for
// caching runs by scenario.
std::string scenario_hash(const Scenario& s);

}  // namespace vibcon
