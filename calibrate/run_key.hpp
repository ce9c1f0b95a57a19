// The run cache key: a hash of everything that decides a DEM run's result (the scenario, the
// DEM settings, the measurement window, the seed, the engine and its physics version), and
// nothing that does not (threads, MPI ranks, output paths, vibcon's own version).
//
// The scenario and the settings enter as their difference from a frozen reference (the values
// of DEM physics version 1, below in run_key.cpp). So:
//   - a new scenario or settings field whose neutral value is added to that reference leaves
//     every existing key unchanged (a new contact law with today's law as its default);
//   - changing a default value changes the key of every run that used it, since the run's
//     value now differs from the reference;
//   - a change of the engine's physics (the contact law's arithmetic, the time integration)
//     bumps dem::physics_version, which is part of every embedded key.
#pragma once
#include <string>

#include <nlohmann/json.hpp>

#include "core/scenario.hpp"
#include "dem/run.hpp"
#include "dem/settings.hpp"

namespace vibcon::calibrate {

struct DemEngine;

// The JSON whose hash is the key; readable, for manifests and messages.
nlohmann::json run_key_json(const Scenario& s, const dem::DemSettings& d, const dem::RunOptions& o,
                            const DemEngine& engine);
// 16 hex digits.
std::string run_key(const Scenario& s, const dem::DemSettings& d, const dem::RunOptions& o,
                    const DemEngine& engine);

// The frozen references the scenario and the settings are compared with.
const nlohmann::json& run_key_scenario_reference();
const nlohmann::json& run_key_settings_reference();

}  // namespace vibcon::calibrate
