// The paper's observation rule for the flow state (see observed_state.hpp).
#include "core/observed_state.hpp"

#include <cmath>

#include "core/input_error.hpp"
#include "core/scenario.hpp"
#include "core/units.hpp"

namespace vibcon {

double heap_length_m(const Scenario& s) {
  const double tan_repose = s.material.friction_pp;
  if (!(tan_repose > 0.0)) throw_bad_field("material.friction_pp", tan_repose, "must be > 0 for a heap to stand");
  const double cross_section_m2 = s.bed.sample_volume_m3 / s.trough.width_m;
  const double height_m = std::sqrt(cross_section_m2 * tan_repose);
  return 2.0 * height_m / tan_repose;
}

ObservationWindow paper_observation(const Scenario& s, double duration_s) {
  // A state is what a run shows over many periods; a second is the shortest such watch here.
  require_in_closed("observation duration_s", duration_s, 1.0, 1e6);
  const double heap_m = heap_length_m(s);
  if (heap_m >= s.trough.length_m)
    throw_bad_field("bed.sample_volume_mm3", s.bed.sample_volume_m3 / units::mm3,
                    "the heap (" + format_number(units::m_to_mm(heap_m), 4) + " mm long at the angle of repose) must be shorter than the trough (" +
                        format_number(units::m_to_mm(s.trough.length_m), 4) + " mm)");
  const double gap_m = 0.5 * (s.trough.length_m - heap_m);
  return ObservationWindow{duration_s, gap_m, gap_m};
}

FlowState observed_flow_state(double v_c, const ObservationWindow& w) {
  const double travel_m = v_c * w.duration_s;
  if (travel_m >= w.distance_to_hole_m) return FlowState::Conveyed;
  if (-travel_m >= w.distance_to_bottom_m) return FlowState::DownToBottom;
  return FlowState::Stationary;
}

double observable_velocity_m_s(const ObservationWindow& w) { return w.distance_to_hole_m / w.duration_s; }

}  // namespace vibcon
