// The paper's observation rule: the heap's size from its volume, and the state from how far
// the heap moves within the run.
#include <catch2/catch.hpp>

#include <cmath>

#include "core/input_error.hpp"
#include "core/observed_state.hpp"
#include "core/scenario.hpp"

using Catch::Matchers::WithinRel;
using namespace vibcon;

TEST_CASE("the paper's heap: a ridge whose cross-section holds the sample at the friction angle") {
  const Scenario s = paper_scenario();
  const double l = heap_length_m(s);
  // A triangle of base l and slopes tan(phi) = mu_pp holds V_tot / W.
  const double height = 0.5 * l * s.material.friction_pp;
  CHECK_THAT(0.5 * l * height, WithinRel(s.bed.sample_volume_m3 / s.trough.width_m, 1e-12));
  CHECK_THAT(l, WithinRel(19.1485e-3, 1e-4));  // 550 mm3 over 10 mm at atan(0.6)
  // Four times the sample doubles the length (the cross-section goes with the square).
  Scenario big = s;
  big.bed.sample_volume_m3 *= 4.0;
  CHECK_THAT(heap_length_m(big), WithinRel(2.0 * l, 1e-12));
}

TEST_CASE("the state is where the heap gets within the run") {
  const Scenario s = paper_scenario();
  const ObservationWindow w = paper_observation(s, 60.0);
  CHECK_THAT(w.distance_to_hole_m, WithinRel(0.5 * (0.080 - heap_length_m(s)), 1e-12));
  CHECK(w.distance_to_bottom_m == w.distance_to_hole_m);  // heaped in the middle
  const double v_min = observable_velocity_m_s(w);
  CHECK_THAT(v_min, WithinRel(w.distance_to_hole_m / 60.0, 1e-12));
  CHECK(observed_flow_state(1.01 * v_min, w) == FlowState::Conveyed);
  CHECK(observed_flow_state(0.99 * v_min, w) == FlowState::Stationary);
  CHECK(observed_flow_state(-1.01 * v_min, w) == FlowState::DownToBottom);
  CHECK(observed_flow_state(-0.99 * v_min, w) == FlowState::Stationary);
  CHECK(observed_flow_state(0.0, w) == FlowState::Stationary);
  // A creep that the velocity rule calls State 3 (0.5 mm/s) is State 1 in a 20 s run and State
  // 3 in a 2 min one: the run's length is what decides.
  CHECK(classify_flow(0.5e-3) == FlowState::Conveyed);
  CHECK(observed_flow_state(0.5e-3, paper_observation(s, 20.0)) == FlowState::Stationary);
  CHECK(observed_flow_state(0.5e-3, paper_observation(s, 120.0)) == FlowState::Conveyed);
}

TEST_CASE("an observation that cannot be made is refused, naming the field") {
  Scenario s = paper_scenario();
  CHECK_THROWS_WITH(paper_observation(s, 0.0), Catch::Contains("duration_s"));
  CHECK_THROWS_AS(paper_observation(s, std::nan("")), InputError);
  s.bed.sample_volume_m3 = 20000e-9;  // a ridge 115 mm long in an 80 mm trough
  CHECK_THROWS_WITH(paper_observation(s, 60.0), Catch::Contains("bed.sample_volume_mm3") && Catch::Contains("shorter than the trough"));
}
