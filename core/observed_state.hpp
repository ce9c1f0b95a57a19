// The flow state as the paper's experiment judged it: by what was seen during a run of finite
// length. The heap, poured in the middle of the trough, is State 3 when it reaches the
// discharge hole (+x end) within the run, State 2 when it reaches the bottom end (-x), State 1
// otherwise. A slow creep that vibcon's velocity rule (|v_c| > 0.05 mm/s) calls State 3 needs
// minutes to cross the trough, so the two rules differ exactly where the paper's A_c and f_c
// lie. The paper gives no run length; it is an input here.
#pragma once
#include "core/metrics.hpp"

namespace vibcon {

struct Scenario;

struct ObservationWindow {
  double duration_s = 0.0;            // how long the run is watched
  double distance_to_hole_m = 0.0;    // from the heap's uphill foot to the discharge hole
  double distance_to_bottom_m = 0.0;  // from the heap's downhill foot to the bottom end
};

// The heap's length along the trough: the sample (bulk volume V_tot) heaped across the whole
// width W as a ridge at the angle of repose, taken as the friction angle atan(mu_pp):
// cross-section V_tot / W = H^2 / tan(phi), foot to foot 2 H / tan(phi).
double heap_length_m(const Scenario& s);

// The scenario's heap in the middle of its trough, watched for duration_s. Throws InputError
// naming the field when the duration is not positive or the heap is longer than the trough.
ObservationWindow paper_observation(const Scenario& s, double duration_s);

// State 3 when the heap's front, moving at v_c, covers distance_to_hole_m within the run;
// State 2 when it covers distance_to_bottom_m downhill; State 1 otherwise. The whole heap is
// taken to move at its mean v_c: the front of a spreading heap moves faster, so this rule
// errs towards State 1.
FlowState observed_flow_state(double conveying_velocity_m_s, const ObservationWindow& w);

// The smallest |v_c| that the run shows as flow toward the hole: distance_to_hole_m / duration.
double observable_velocity_m_s(const ObservationWindow& w);

}  // namespace vibcon
