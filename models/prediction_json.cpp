// The model result's JSON writer and reader.
#include "models/prediction_json.hpp"

#include <stdexcept>

#include "core/json_fields.hpp"
#include "core/units.hpp"

namespace vibcon {

nlohmann::json to_json(const Prediction& p) {
  return {{"model", p.model},
          {"conveying_velocity_mm_s", units::m_to_mm(p.conveying_velocity_m_s)},
          {"period_spread_mm_s", units::m_to_mm(p.period_spread_m_s)},
          {"standard_error_mm_s", units::m_to_mm(p.standard_error_m_s)},
          {"flow_state", state_number(p.state)},
          {"flow_state_description", state_description(p.state)},
          {"conveying_rate_per_s", p.conveying_rate_per_s},
          {"vibration_strength", p.vibration_strength},
          {"tips_crossed_per_period", p.tips_crossed_per_period},
          {"stick_fraction", p.stick_fraction},
          {"periods_simulated", p.periods_simulated},
          {"steady", p.steady},
          {"steady_period_multiple", p.steady_period_multiple},
          {"confined", p.confined},
          {"extra", p.extra}};
}

Prediction prediction_from_json(const nlohmann::json& j, const std::string& where) {
  if (!j.is_object()) throw std::runtime_error(where + ": a model result must be a JSON object");
  const JsonFields f{j, where, "model result"};
  Prediction p;
  p.model = f.get<std::string>("model");
  p.conveying_velocity_m_s = units::mm_to_m(f.get<double>("conveying_velocity_mm_s"));
  p.period_spread_m_s = units::mm_to_m(f.get<double>("period_spread_mm_s"));
  p.standard_error_m_s = units::mm_to_m(f.get<double>("standard_error_mm_s"));
  const int state = f.get<int>("flow_state");
  if (state < 1 || state > 3)
    throw std::runtime_error(where + ": model result flow_state " + std::to_string(state) + " is not 1, 2 or 3");
  p.state = static_cast<FlowState>(state);
  p.conveying_rate_per_s = f.get<double>("conveying_rate_per_s");
  p.vibration_strength = f.get<double>("vibration_strength");
  p.tips_crossed_per_period = f.get<double>("tips_crossed_per_period");
  p.stick_fraction = f.get<double>("stick_fraction");
  if (!(p.stick_fraction >= 0.0 && p.stick_fraction <= 1.0))
    throw std::runtime_error(where + ": model result stick_fraction " + j.at("stick_fraction").dump() +
                             " is outside [0, 1]");
  p.periods_simulated = f.get<int>("periods_simulated");
  p.steady = f.get<bool>("steady");
  p.steady_period_multiple = f.get<int>("steady_period_multiple");
  p.confined = f.get<bool>("confined");
  p.extra = f.get<std::map<std::string, double>>("extra");
  return p;
}

}  // namespace vibcon
