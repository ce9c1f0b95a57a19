// The calibrated range: building it from the fit's scenarios and checking a scenario against it.
#include "core/calibrated_range.hpp"

#include <algorithm>
#include <cmath>

#include "core/design_variables.hpp"
#include "core/input_error.hpp"
#include "core/metrics.hpp"
#include "core/units.hpp"

namespace vibcon {

const std::vector<std::string>& calibrated_quantity_names() {
  static const std::vector<std::string> names = {
      "amplitude_mm", "frequency_hz", "vibration_strength", "incline_deg", "bed_depth_mm",
      "tan_alpha",    "tan_beta",     "fin_height_mm",      "gravity_m_s2"};
  return names;
}

bool is_fin_quantity(const std::string& name) {
  return name == "tan_alpha" || name == "tan_beta" || name == "fin_height_mm";
}

double calibrated_quantity(const Scenario& s, const std::string& name) {
  if (name == "vibration_strength") return vibration_strength(s);
  if (name == "bed_depth_mm") return units::m_to_mm(s.bed.effective_depth_m(s.trough));
  return get_design_variable(s, name);
}

bool in_range(const QuantityRange& q, double v) {
  const double slack = 1e-9 * std::max({std::abs(q.lower), std::abs(q.upper), 1e-300});
  return v >= q.lower - slack && v <= q.upper + slack;
}

const QuantityRange* find_range(const CalibratedRange& r, const std::string& name) {
  for (const QuantityRange& q : r.ranges)
    if (q.name == name) return &q;
  return nullptr;
}

CalibratedRange calibrated_range_of(const std::vector<Scenario>& scenarios) {
  if (scenarios.empty()) throw InputError("calibrated range: no data points");
  CalibratedRange r;
  for (const Scenario& s : scenarios) (s.trough.fins.is_smooth() ? r.smooth_floor : r.fins) = true;
  for (const std::string& name : calibrated_quantity_names()) {
    if (is_fin_quantity(name) && !r.fins) continue;
    QuantityRange q{name, INFINITY, -INFINITY};
    for (const Scenario& s : scenarios) {
      if (is_fin_quantity(name) && s.trough.fins.is_smooth()) continue;
      const double v = calibrated_quantity(s, name);
      q.lower = std::min(q.lower, v);
      q.upper = std::max(q.upper, v);
    }
    r.ranges.push_back(q);
  }
  return r;
}

namespace {
std::string text(double x) { return format_number(x, 4); }
}  // namespace

std::vector<std::string> outside_calibrated_range(const CalibratedRange& range, const Scenario& s) {
  std::vector<std::string> out;
  const bool smooth = s.trough.fins.is_smooth();
  if (smooth && !range.smooth_floor) out.push_back("a smooth floor (calibrated on finned floors only)");
  if (!smooth && !range.fins) out.push_back("a finned floor (calibrated on a smooth floor only)");
  for (const QuantityRange& q : range.ranges) {
    if (is_fin_quantity(q.name) && smooth) continue;
    const double v = calibrated_quantity(s, q.name);
    if (in_range(q, v)) continue;
    out.push_back(q.name + " = " + text(v) + " is " + (v < q.lower ? "below" : "above") +
                  " the calibrated " + text(q.lower) + ".." + text(q.upper));
  }
  return out;
}

}  // namespace vibcon
