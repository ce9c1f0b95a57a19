// The calibration objective behaves as documented: velocity residuals scaled by sigma and
// weight, the state penalty zero when the state agrees and growing with the depth of a miss.
#include <catch2/catch.hpp>

#include <cmath>

#include "calibrate/objective.hpp"
#include "calibrate_test_support.hpp"

using namespace vibcon;
using namespace vibcon::calibrate;

namespace {
Prediction at_velocity(double v) {
  Prediction p;
  p.conveying_velocity_m_s = v;
  p.state = classify_flow(v);
  return p;
}
}  // namespace

TEST_CASE("velocity residual is (model - observed) / sigma times sqrt(weight)", "[calibrate][objective]") {
  DataPoint p = test::dem_point("a", 0.4, 40);
  p.velocity_m_s = 2e-3;
  p.velocity_sigma_m_s = 0.3e-3;
  p.weight = 4.0;
  ObjectiveSettings s;
  s.velocity_floor_m_s = 0.4e-3;  // sigma = hypot(0.3, 0.4) = 0.5 mm/s
  const auto r = residuals({p}, {at_velocity(3e-3)}, s);
  REQUIRE(r.size() == 1);
  CHECK(r[0] == Approx(2.0 * 1e-3 / 0.5e-3));
  s.dem_weight = 0.25;  // the source weight multiplies the point's
  CHECK(residuals({p}, {at_velocity(3e-3)}, s)[0] == Approx(1e-3 / 0.5e-3));
}

TEST_CASE("state penalty: zero when allowed, at least sqrt(P), deeper misses cost more", "[calibrate][objective]") {
  DataPoint p = test::dem_point("s", 0.2, 70);
  p.allowed_states = {FlowState::Conveyed};
  ObjectiveSettings s;
  s.state_penalty = 9.0;
  CHECK(residuals({p}, {at_velocity(2e-3)}, s)[0] == 0.0);
  const double at_edge = residuals({p}, {at_velocity(0.0)}, s)[0];
  const double deep = residuals({p}, {at_velocity(-3e-3)}, s)[0];
  CHECK(at_edge == Approx(3.0 * std::sqrt(1.0 + stationary_velocity_m_s / s.state_velocity_scale_m_s)));
  CHECK(deep > at_edge);
  CHECK(deep == Approx(3.0 * std::sqrt(1.0 + (3e-3 + stationary_velocity_m_s) / 1e-3)));
}

TEST_CASE("a set of allowed states (a threshold seen from one side) accepts each of them", "[calibrate][objective]") {
  DataPoint p = test::dem_point("below", 0.2, 50);
  p.allowed_states = {FlowState::Stationary, FlowState::DownToBottom};
  ObjectiveSettings s;
  CHECK(residuals({p}, {at_velocity(0.0)}, s)[0] == 0.0);
  CHECK(residuals({p}, {at_velocity(-2e-3)}, s)[0] == 0.0);
  CHECK(residuals({p}, {at_velocity(+2e-3)}, s)[0] > 0.0);
}

TEST_CASE("layout: one velocity and one state slot per observing point", "[calibrate][objective]") {
  DataPoint a = test::dem_point("a", 0.4, 40), b = test::dem_point("b", 0.2, 40);
  a.velocity_m_s = 1e-3;
  a.allowed_states = {FlowState::Conveyed};
  b.allowed_states = {FlowState::DownToBottom};
  const auto slots = residual_layout({a, b});
  REQUIRE(slots.size() == 3);
  CHECK(slots[0].kind == ResidualKind::Velocity);
  CHECK(slots[2].point == 1);
  CHECK(slots[2].kind == ResidualKind::State);
}
