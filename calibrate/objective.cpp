// Residuals of the calibration objective (see objective.hpp for the definitions).
#include "calibrate/objective.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/input_error.hpp"
#include "core/units.hpp"

namespace vibcon::calibrate {

void validate(const ObjectiveSettings& s) {
  require_positive("velocity_floor_mm_s", units::m_to_mm(s.velocity_floor_m_s));
  require_non_negative("state_penalty", s.state_penalty);
  require_positive("state_velocity_scale_mm_s", units::m_to_mm(s.state_velocity_scale_m_s));
  require_non_negative("dem_weight", s.dem_weight);
  require_non_negative("experiment_weight", s.experiment_weight);
  if (s.dem_weight == 0.0 && s.experiment_weight == 0.0)
    throw InputError("dem_weight and experiment_weight are both 0: nothing to fit");
}

std::vector<ResidualSlot> residual_layout(const std::vector<DataPoint>& points) {
  std::vector<ResidualSlot> slots;
  for (size_t i = 0; i < points.size(); ++i) {
    if (points[i].velocity_m_s) slots.push_back({static_cast<int>(i), ResidualKind::Velocity});
    if (!points[i].allowed_states.empty()) slots.push_back({static_cast<int>(i), ResidualKind::State});
  }
  return slots;
}

double point_weight(const DataPoint& p, const ObjectiveSettings& s) {
  return p.weight * (p.source == Source::Dem ? s.dem_weight : s.experiment_weight);
}

double velocity_sigma(const DataPoint& p, const ObjectiveSettings& s) {
  return std::hypot(p.velocity_sigma_m_s, s.velocity_floor_m_s);
}

namespace {

// Distance of v from the band of v_c values that core classifies as `state`.
double distance_to_state(double v, FlowState state) {
  const double t = stationary_velocity_m_s;
  switch (state) {
    case FlowState::Stationary: return std::max(0.0, std::abs(v) - t);
    case FlowState::DownToBottom: return std::max(0.0, v + t);
    case FlowState::Conveyed: return std::max(0.0, t - v);
  }
  return 0.0;
}

}  // namespace

bool state_agrees(const DataPoint& p, double v) {
  const FlowState model = classify_flow(v);
  return std::find(p.allowed_states.begin(), p.allowed_states.end(), model) != p.allowed_states.end();
}

std::vector<double> residuals(const std::vector<DataPoint>& points,
                              const std::vector<Prediction>& predictions,
                              const ObjectiveSettings& s) {
  std::vector<double> r;
  for (const ResidualSlot& slot : residual_layout(points)) {
    const DataPoint& p = points[slot.point];
    const double v = predictions.at(slot.point).conveying_velocity_m_s;
    const double w = point_weight(p, s);
    if (slot.kind == ResidualKind::Velocity) {
      r.push_back(std::sqrt(w) * (v - *p.velocity_m_s) / velocity_sigma(p, s));
    } else if (state_agrees(p, v)) {
      r.push_back(0.0);
    } else {
      double d = std::numeric_limits<double>::infinity();
      for (FlowState st : p.allowed_states) d = std::min(d, distance_to_state(v, st));
      r.push_back(std::sqrt(w * s.state_penalty * (1.0 + d / s.state_velocity_scale_m_s)));
    }
  }
  return r;
}

}  // namespace vibcon::calibrate
