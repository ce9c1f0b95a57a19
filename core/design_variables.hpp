// The scenario quantities that sweeps and optimisers vary, by the name they carry at the edges
// (unit in the name), with the one rule for reading and writing each on a Scenario.
#pragma once
#include <string>
#include <vector>

#include "core/scenario.hpp"

namespace vibcon {

// "amplitude_mm", "frequency_hz", "incline_deg", "tan_alpha", "tan_beta", "fin_height_mm",
// "gravity_m_s2".
const std::vector<std::string>& design_variable_names();
bool is_design_variable(const std::string& name);
// tan_alpha, tan_beta and fin_height_mm: the variables a smooth floor does not have.
bool is_fin_variable(const std::string& name);
// The names joined by ", ", for messages that list the valid ones.
std::string design_variable_list();

// Value of the variable in its edge unit; InputError for an unknown name.
double get_design_variable(const Scenario& s, const std::string& name);
// Sets it (rebuilding the drive or fin profile as needed) and validates the whole scenario;
// InputError naming the variable when the value is out of range. Setting a fin variable on a
// smooth floor gives it the paper's fins for the other two.
void set_design_variable(Scenario& s, const std::string& name, double value);

// Values of a sweep axis from text: "start:stop:step" (inclusive), "a,b,c", or one value.
std::vector<double> parse_axis_values(const std::string& name, const std::string& text);

}  // namespace vibcon
