// Registration of every reduced model, and parameter resolution shared by all.
#include "models/registry.hpp"

#include <cmath>

#include "core/input_error.hpp"
#include "models/layered.hpp"
#include "models/oblique.hpp"
#include "models/single_body.hpp"

namespace vibcon {

const std::vector<std::unique_ptr<Model>>& all_models() {
  static const std::vector<std::unique_ptr<Model>> models = [] {
    std::vector<std::unique_ptr<Model>> m;
    m.push_back(std::make_unique<SingleBodyModel>());
    m.push_back(std::make_unique<LayeredModel>());
    m.push_back(std::make_unique<ObliqueModel>());
    return m;
  }();
  return models;
}

std::vector<std::string> model_names() {
  std::vector<std::string> names;
  for (const auto& m : all_models()) names.push_back(m->name());
  return names;
}

const Model& find_model(const std::string& name) {
  for (const auto& m : all_models())
    if (m->name() == name) return *m;
  std::string known;
  for (const auto& n : model_names()) known += (known.empty() ? "" : ", ") + n;
  throw_bad_field("model", "\"" + name + "\"", "must be one of " + known);
}

void validate(const PredictOptions& o) {
  require_in_closed("relative_tolerance", o.relative_tolerance, 1e-14, 1e-3);
  require_in_closed("absolute_tolerance_scale", o.absolute_tolerance_scale, 1e-14, 1e-2);
  if (o.min_periods < 1 || o.min_periods > 100000) throw_bad_field("min_periods", o.min_periods, "must be in [1, 100000]");
  if (o.max_periods < o.min_periods || o.max_periods > 100000)
    throw_bad_field("max_periods", o.max_periods, "must be in [min_periods, 100000]");
  if (o.samples_per_period < 4 || o.samples_per_period > 10000)
    throw_bad_field("samples_per_period", o.samples_per_period, "must be in [4, 10000]");
  if (o.trajectory_periods < 1 || o.trajectory_periods > 10000)
    throw_bad_field("trajectory_periods", o.trajectory_periods, "must be in [1, 10000]");
}

FreeParameter find_parameter(const Model& m, const std::string& name, const std::string& field) {
  const std::vector<FreeParameter> params = m.parameters();
  for (const FreeParameter& p : params)
    if (p.name == name) return p;
  if (const std::string retired = m.retired_parameter(name); !retired.empty())
    throw InputError(field + " " + name + ": " + retired);
  std::string known;
  for (const auto& p : params) known += (known.empty() ? "" : ", ") + p.name;
  throw InputError(field + " " + name + ": unknown; the model's parameters are " + (known.empty() ? "none" : known));
}

ParameterValues resolve_parameters(const Model& m, const ParameterValues& given) {
  ParameterValues out;
  for (const auto& p : m.parameters()) out[p.name] = p.default_value;
  for (const auto& [name, value] : given) {
    const FreeParameter p = find_parameter(m, name, m.name() + " parameter");
    const std::string field = m.name() + "." + name;
    require_in_closed(field, value, p.lower, p.upper);
    if (p.kind == ParameterKind::Switch && value != 0.0 && value != 1.0)
      throw_bad_field(field, value, "is a switch: 0 (off) or 1 (on)");
    if (p.kind == ParameterKind::WholeNumber && value != std::floor(value))
      throw_bad_field(field, value, "must be a whole number in [" + format_number(p.lower) + ", " +
                                        format_number(p.upper) + "]");
    out[name] = value;
  }
  return out;
}

double parse_parameter_value(const FreeParameter& p, const std::string& text, const std::string& field) {
  if (p.kind == ParameterKind::Switch) {
    if (text == "on" || text == "true") return 1.0;
    if (text == "off" || text == "false") return 0.0;
  }
  try {
    return parse_finite_number(field, text);
  } catch (const InputError&) {
    if (p.kind != ParameterKind::Switch) throw;
    throw_bad_field(field, "\"" + text + "\"", "is a switch: on, off, true, false, 1 or 0");
  }
}

}  // namespace vibcon
