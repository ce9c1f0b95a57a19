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

// A provenance object without its making stamp: "commit", "created_utc" and "command" (from
// which build, when and by which command line a file was made), to tell whether two files hold
// the same result. Anything that is not an object is returned as it is.
nlohmann::json without_making_stamp(nlohmann::json provenance);

// Current UTC time, ISO 8601.
std::string utc_timestamp();

}  // namespace vibcon
