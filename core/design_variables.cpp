// Named access to the variables of a design.
#include "core/design_variables.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "core/input_error.hpp"
#include "core/units.hpp"

namespace vibcon {

const std::vector<std::string>& design_variable_names() {
  static const std::vector<std::string> names = {"amplitude_mm", "frequency_hz", "incline_deg",
                                                 "tan_alpha",    "tan_beta",     "fin_height_mm",
                                                 "gravity_m_s2"};
  return names;
}

std::string design_variable_list() {
  std::string out;
  for (const auto& n : design_variable_names()) out += (out.empty() ? "" : ", ") + n;
  return out;
}

bool is_fin_variable(const std::string& name) {
  return name == "tan_alpha" || name == "tan_beta" || name == "fin_height_mm";
}

bool is_design_variable(const std::string& name) {
  const auto& n = design_variable_names();
  return std::find(n.begin(), n.end(), name) != n.end();
}

namespace {
[[noreturn]] void unknown(const std::string& name) {
  std::string known;
  for (const auto& n : design_variable_names()) known += (known.empty() ? "" : ", ") + n;
  throw_bad_field("variable", "\"" + name + "\"", "must be one of " + known);
}
}  // namespace

double get_design_variable(const Scenario& s, const std::string& name) {
  const FinProfile& f = s.trough.fins;
  if (name == "amplitude_mm") return units::m_to_mm(s.drive.amplitude_m());
  if (name == "frequency_hz") return s.drive.frequency_hz();
  if (name == "incline_deg") return units::rad_to_deg(s.trough.incline_rad);
  if (name == "tan_alpha") return f.is_smooth() ? 0.0 : f.tan_alpha();
  if (name == "tan_beta") return f.is_smooth() ? 0.0 : f.tan_beta();
  if (name == "fin_height_mm") return f.is_smooth() ? 0.0 : units::m_to_mm(f.height_m());
  if (name == "gravity_m_s2") return s.environment.gravity_m_s2;
  unknown(name);
}

void set_design_variable(Scenario& s, const std::string& name, double value) {
  require_finite(name, value);
  const FinProfile& f = s.trough.fins;
  const double ta = f.is_smooth() ? 2.0 : f.tan_alpha();
  const double tb = f.is_smooth() ? 0.5 : f.tan_beta();
  const double h = f.is_smooth() ? 0.4e-3 : f.height_m();
  try {
    if (name == "amplitude_mm") {
      s.drive = drive_at(s, units::mm_to_m(value), s.drive.frequency_hz());
    } else if (name == "frequency_hz") {
      s.drive = drive_at(s, s.drive.amplitude_m(), value);  // the modal Z follows f
    } else if (name == "incline_deg") {
      require_in_open(name, value, -90.0, 90.0);
      s.trough.incline_rad = units::deg_to_rad(value);
    } else if (name == "tan_alpha") {
      s.trough.fins = FinProfile::sawtooth(value, tb, h);
    } else if (name == "tan_beta") {
      s.trough.fins = FinProfile::sawtooth(ta, value, h);
    } else if (name == "fin_height_mm") {
      s.trough.fins = FinProfile::sawtooth(ta, tb, units::mm_to_m(value));
    } else if (name == "gravity_m_s2") {
      require_positive(name, value);
      s.environment = Environment{"custom", value};
    } else {
      unknown(name);
    }
    validate(s);
  } catch (const InputError& e) {
    std::ostringstream v;
    v.precision(10);
    v << value;
    throw InputError(name + " = " + v.str() + ": " + e.what());
  }
}

std::vector<double> parse_axis_values(const std::string& name, const std::string& text) {
  auto number = [&](const std::string& item) {
    try {
      return parse_finite_number(name, item);
    } catch (const InputError&) {
      throw InputError(name + " = \"" + text + "\": \"" + item +
                       "\" is not a number (use start:stop:step, a,b,c or one value)");
    }
  };
  std::vector<double> values;
  if (text.find(':') != std::string::npos) {
    std::vector<std::string> parts;
    std::stringstream ss(text);
    for (std::string p; std::getline(ss, p, ':');) parts.push_back(p);
    if (parts.size() != 3)
      throw InputError(name + " = \"" + text + "\": a range is start:stop:step");
    const double a = number(parts[0]), b = number(parts[1]), step = number(parts[2]);
    if (!(step > 0.0)) throw InputError(name + " = \"" + text + "\": step must be > 0");
    if (b < a) throw InputError(name + " = \"" + text + "\": stop must be >= start");
    const long n = std::lround(std::floor((b - a) / step + 1e-9)) + 1;
    if (n > 100000) throw InputError(name + " = \"" + text + "\": more than 100000 values");
    for (long i = 0; i < n; ++i) values.push_back(a + static_cast<double>(i) * step);
  } else {
    std::stringstream ss(text);
    for (std::string p; std::getline(ss, p, ',');) values.push_back(number(p));
  }
  if (values.empty()) throw InputError(name + " = \"" + text + "\": no values");
  return values;
}

}  // namespace vibcon
