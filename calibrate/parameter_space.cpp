// Free parameters, bounds and the search coordinates of a calibration.
#include "calibrate/parameter_space.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "core/input_error.hpp"

namespace vibcon::calibrate {

double ParameterSpace::to_value(size_t k, double u) const {
  const FreeSpec& f = free[k];
  u = std::clamp(u, 0.0, 1.0);
  return f.logarithmic ? f.lower * std::pow(f.upper / f.lower, u) : f.lower + u * (f.upper - f.lower);
}

double ParameterSpace::to_unit(size_t k, double value) const {
  const FreeSpec& f = free[k];
  return f.logarithmic ? std::log(value / f.lower) / std::log(f.upper / f.lower)
                       : (value - f.lower) / (f.upper - f.lower);
}

double ParameterSpace::value_per_unit(size_t k, double u) const {
  const FreeSpec& f = free[k];
  return f.logarithmic ? to_value(k, u) * std::log(f.upper / f.lower) : f.upper - f.lower;
}

ParameterValues ParameterSpace::values(const std::vector<double>& u) const {
  ParameterValues v = fixed;
  for (size_t k = 0; k < free.size(); ++k) v[free[k].name] = to_value(k, u[k]);
  return v;
}

namespace {

std::pair<std::string, std::string> split(const std::string& item, char sep, const std::string& option,
                                          const std::string& form) {
  const auto at = item.find(sep);
  if (at == std::string::npos || at == 0 || at + 1 == item.size())
    throw InputError(option + " " + item + ": expected " + form);
  return {item.substr(0, at), item.substr(at + 1)};
}


}  // namespace

ParameterSpace make_parameter_space(const Model& model, const std::vector<std::string>& free_names,
                                    const std::vector<std::string>& bounds,
                                    const std::vector<std::string>& fixed) {
  const auto params = model.parameters();
  ParameterSpace space;
  for (const auto& p : params) space.fixed[p.name] = p.default_value;

  std::vector<std::string> names = free_names;
  if (names.empty())
    for (const auto& p : params)
      if (p.fitted()) names.push_back(p.name);
  for (const auto& item : fixed) {
    const auto [name, text] = split(item, '=', "--fix", "NAME=VALUE");
    const FreeParameter p = find_parameter(model, name, "--fix");
    const double v = parse_parameter_value(p, text, "--fix " + name);
    require_in_closed("--fix " + name, v, p.lower, p.upper);
    if (!p.fitted()) resolve_parameters(model, {{name, v}});  // a whole number or a switch
    space.fixed[name] = v;
    names.erase(std::remove(names.begin(), names.end(), name), names.end());
    if (std::find(free_names.begin(), free_names.end(), name) != free_names.end())
      throw InputError("--fix " + name + ": also named in --free");
  }
  for (const auto& name : names) {
    const FreeParameter p = find_parameter(model, name, "--free");
    if (!p.fitted())
      throw InputError("--free " + name + ": " +
                       (p.kind == ParameterKind::Switch ? std::string("a switch") : std::string("only whole values are valid")) +
                       ", so it cannot be fitted; hold it with --fix " + name + "=VALUE and compare fits");
    if (std::any_of(space.free.begin(), space.free.end(), [&](const FreeSpec& f) { return f.name == name; }))
      throw InputError("--free " + name + ": named twice");
    space.free.push_back({p.name, p.unit, p.lower, p.upper, p.default_value, false});
  }
  if (space.free.empty())
    throw InputError("model " + model.name() + ": no free parameter to fit (name some with --free)");

  for (const auto& item : bounds) {
    const auto [name, range] = split(item, '=', "--bounds", "NAME=LOWER:UPPER");
    const auto [lo_text, hi_text] = split(range, ':', "--bounds " + name, "LOWER:UPPER");
    auto it = std::find_if(space.free.begin(), space.free.end(), [&](const FreeSpec& f) { return f.name == name; });
    if (it == space.free.end()) throw InputError("--bounds " + name + ": not a free parameter of this fit");
    const FreeParameter p = find_parameter(model, name, "--bounds");
    const double lo = parse_finite_number("--bounds " + name + " lower", lo_text);
    const double hi = parse_finite_number("--bounds " + name + " upper", hi_text);
    std::ostringstream why;
    why << "the model allows [" << p.lower << ", " << p.upper << "] and the bounds must hold the default "
        << p.default_value;
    if (!(lo < hi) || lo < p.lower || hi > p.upper || p.default_value < lo || p.default_value > hi)
      throw InputError("--bounds " + item + ": " + why.str());
    it->lower = lo;
    it->upper = hi;
  }
  for (FreeSpec& f : space.free) f.logarithmic = f.lower > 0.0 && f.upper / f.lower >= 100.0;
  return space;
}

std::vector<std::string> fixes_from(const ParameterValues& held, const std::vector<std::string>& free_names,
                                    const std::vector<std::string>& fixed) {
  auto named = [](const std::vector<std::string>& list, const std::string& name) {
    return std::any_of(list.begin(), list.end(), [&](const std::string& item) {
      return item.substr(0, item.find('=')) == name;
    });
  };
  std::vector<std::string> out = fixed;
  for (const auto& [name, value] : held)
    if (!named(free_names, name) && !named(fixed, name))
      out.push_back(name + "=" + format_number(value, 17));  // 17 digits: the double back exactly
  return out;
}

}  // namespace vibcon::calibrate
