// The model result's JSON writer and reader.
#include "models/prediction_json.hpp"

#include <stdexcept>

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

namespace {

template <class T>
T field(const nlohmann::json& j, const char* key, const std::string& where) {
  if (!j.contains(key)) throw std::runtime_error(where + ": model result without \"" + key + "\"");
  try {
    return j.at(key).get<T>();
  } catch (const nlohmann::json::exception&) {
    throw std::runtime_error(where + ": model result key \"" + key + "\" holds " + j.at(key).dump() +
                             ", not the expected type");
  }
}

}  // namespace

Prediction prediction_from_json(const nlohmann::json& j, const std::string& where) {
  if (!j.is_object()) throw std::runtime_error(where + ": a model result must be a JSON object");
  Prediction p;
  p.model = field<std::string>(j, "model", where);
  p.conveying_velocity_m_s = units::mm_to_m(field<double>(j, "conveying_velocity_mm_s", where));
  p.period_spread_m_s = units::mm_to_m(field<double>(j, "period_spread_mm_s", where));
  p.standard_error_m_s = units::mm_to_m(field<double>(j, "standard_error_mm_s", where));
  const int state = field<int>(j, "flow_state", where);
  if (state < 1 || state > 3)
    throw std::runtime_error(where + ": model result flow_state " + std::to_string(state) + " is not 1, 2 or 3");
  p.state = static_cast<FlowState>(state);
  p.conveying_rate_per_s = field<double>(j, "conveying_rate_per_s", where);
  p.vibration_strength = field<double>(j, "vibration_strength", where);
  p.tips_crossed_per_period = field<double>(j, "tips_crossed_per_period", where);
  p.stick_fraction = field<double>(j, "stick_fraction", where);
  if (!(p.stick_fraction >= 0.0 && p.stick_fraction <= 1.0))
    throw std::runtime_error(where + ": model result stick_fraction " + j.at("stick_fraction").dump() +
                             " is outside [0, 1]");
  p.periods_simulated = field<int>(j, "periods_simulated", where);
  p.steady = field<bool>(j, "steady", where);
  p.steady_period_multiple = field<int>(j, "steady_period_multiple", where);
  p.confined = field<bool>(j, "confined", where);
  p.extra = field<std::map<std::string, double>>(j, "extra", where);
  return p;
}

}  // namespace vibcon
