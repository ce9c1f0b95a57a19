// The scenario of one data or campaign point: a base scenario with named overrides, each named
// with its unit. The design variables of core plus the bed size (depth for a periodic cell,
// particle count for a heap) and a smooth floor, so a dataset point and a DEM run name the same
// scenario in the same words.
#pragma once
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/scenario.hpp"

namespace vibcon::calibrate {

// design_variable_names() + "bed_depth_mm", "particle_count", "smooth_floor".
const std::vector<std::string>& override_names();
bool is_override_name(const std::string& name);

// Applies {"amplitude_mm": 0.4, ...} in a fixed order (fin geometry first, then the drive) so
// the result does not depend on the order of the keys; validates the scenario. InputError
// naming `where`, the key and the value for an unknown key or a bad value.
Scenario apply_overrides(const Scenario& base, const nlohmann::json& overrides,
                         const std::string& where);

}  // namespace vibcon::calibrate
