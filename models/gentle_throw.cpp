// The gentle faces' throw: the thrown fraction and the layers' means after it.
#include "models/gentle_throw.hpp"

#include <algorithm>

#include "core/input_error.hpp"
#include "core/metrics.hpp"
#include "models/inelastic_flight.hpp"

namespace vibcon {

double gentle_lift(const Scenario& s) {
  return s.trough.fins.is_smooth() ? 0.0 : vibration_strength(s) * s.trough.fins.tan_beta();
}

GentleThrow gentle_throw(const Scenario& s, const std::vector<double>& layer_m_s,
                         const GentleThrowLaw& law) {
  if (!(law.span_lift > 0.0))
    throw_bad_field("layered.throw_span_lift", law.span_lift, "must be > 0");
  GentleThrow t;
  t.layer_mean_m_s = layer_m_s;
  const int n = static_cast<int>(layer_m_s.size());
  for (double v : layer_m_s) t.bed_mean_m_s += v / n;
  if (!law.enabled || s.trough.fins.is_smooth()) return t;
  t.lift = gentle_lift(s) * law.lift_scale;
  t.thrown_fraction = std::clamp((t.lift - law.onset_lift) / law.span_lift, 0.0, 1.0);
  if (t.thrown_fraction == 0.0) return t;
  const double flight = t.lift - law.onset_lift;  // > 0 here: the lift above the onset
  // The flight starts at the onset, so the floor under it lifts by 1 + (lift - onset) in g.
  t.gravity_drift_m_s = law.gravity_share * s.gravity_along() / s.drive.omega() *
                        inelastic_flight(1.0 + flight).drift_factor;
  t.drift_m_s = -law.drift * s.drive.amplitude_m() * s.drive.omega() * flight + t.gravity_drift_m_s;
  t.bed_mean_m_s = 0.0;
  for (int k = 0; k < n; ++k) {
    t.layer_mean_m_s[k] = (1.0 - t.thrown_fraction) * layer_m_s[k] + t.thrown_fraction * t.drift_m_s;
    t.bed_mean_m_s += t.layer_mean_m_s[k] / n;
  }
  return t;
}

}  // namespace vibcon
