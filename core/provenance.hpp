// Provenance recorded in every result file: tool version and commit, scenario and its hash,
// seed, model, date and the command line, so any result can be traced and remade.
#pragma once
#include <cstdint>
#include <string>

#include <nlohmann/json.hpp>

namespace vibcon {

struct Scenario;

std::string vibcon_version();  // "0.1.0"
std::string vibcon_commit();   // short hash the binary was built from ("-dirty" if modified)
// The command line of this process, set once by the CLI.
void set_command_line(int argc, char** argv);
const std::string& command_line();

// {"tool", "version", "commit", "scenario", "scenario_hash", "seed", "created_utc", "command"}.
nlohmann::json provenance(const Scenario& s, std::uint64_t seed);

// Current UTC time, ISO 8601.
std::string utc_timestamp();

}  // namespace vibcon
