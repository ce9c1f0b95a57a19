// Reading design files.
#include "optimize/design_file.hpp"

#include "core/design_variables.hpp"
#include "core/input_error.hpp"
#include "core/toml_reader.hpp"

namespace vibcon {

DesignVariable& design_variable_entry(std::vector<DesignVariable>& vars, const std::string& name) {
  for (auto& v : vars)
    if (v.name == name) return v;
  vars.push_back({name, 0.0, 0.0, {}});
  return vars.back();
}

void read_design_file(const std::string& path, DesignProblem& p, SearchSettings& ss) {
  TomlTable top(parse_toml_file(path), path, "");
  p.objective = parse_design_objective(top.string("objective", objective_name(p.objective)));
  TomlTable vars = top.table("variables");
  for (const std::string& name : vars.keys()) {
    if (!is_design_variable(name))
      throw InputError(vars.where(name) + ": not a design variable (design variables: " + design_variable_list() + ")");
    TomlTable t = vars.table(name);
    DesignVariable& v = design_variable_entry(p.variables, name);
    v.lower = t.number("lower", v.lower);
    v.upper = t.number("upper", v.upper);
    if (auto f = t.optional_number("fixed")) {
      v.fixed = *f;
      if (!t.has("lower")) v.lower = *f;
      if (!t.has("upper")) v.upper = *f;
    }
    t.reject_unknown_keys();
  }
  vars.reject_unknown_keys();
  TomlTable c = top.table("constraints");
  DesignConstraints& k = p.constraints;
  k.max_gamma = c.number("max_gamma", k.max_gamma);
  k.max_amplitude_mm = c.number("max_amplitude_mm", k.max_amplitude_mm);
  k.min_frequency_hz = c.number("min_frequency_hz", k.min_frequency_hz);
  k.max_frequency_hz = c.number("max_frequency_hz", k.max_frequency_hz);
  k.min_incline_deg = c.number("min_incline_deg", k.min_incline_deg);
  k.min_fin_height_particles = c.number("min_fin_height_particles", k.min_fin_height_particles);
  k.min_face_run_mm = c.number("min_face_run_mm", k.min_face_run_mm);
  k.resonance_hz = c.number("resonance_hz", k.resonance_hz);
  k.resonance_margin_hz = c.number("resonance_margin_hz", k.resonance_margin_hz);
  k.require_conveying = c.boolean("require_conveying", k.require_conveying);
  c.reject_unknown_keys();
  TomlTable r = top.table("robust");
  if (r.has("gravities_m_s2")) p.robust_gravities_m_s2 = r.numbers("gravities_m_s2");
  p.fin_height_tolerance_mm = r.number("fin_height_tolerance_mm", p.fin_height_tolerance_mm);
  r.reject_unknown_keys();
  TomlTable s = top.table("search");
  ss.starts = static_cast<int>(s.integer("starts", ss.starts));
  ss.global_evaluations = static_cast<int>(s.integer("evaluations", ss.global_evaluations));
  ss.local_evaluations = static_cast<int>(s.integer("local_evaluations", ss.local_evaluations));
  ss.seed = static_cast<std::uint64_t>(s.integer("seed", static_cast<long>(ss.seed)));
  s.reject_unknown_keys();
  top.reject_unknown_keys();
}

}  // namespace vibcon
