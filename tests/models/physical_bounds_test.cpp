// The physical bounds of model answers: the checker against hand-made answers on either side
// of each bound, and every registered model over a grid of drives on three planets and three
// bed depths, where each must answer inside them.
#include <catch2/catch.hpp>

#include <cmath>
#include <limits>

#include "models/physical_bounds.hpp"
#include "models/registry.hpp"
#include "test_support.hpp"

using namespace vibcon;

TEST_CASE("the bound is the drive speed plus free fall over the simulated window", "[models][bounds]") {
  const Scenario s = test::at(0.4, 40.0);
  const double drive = 0.4e-3 * 2.0 * M_PI * 40.0;
  CHECK(velocity_bound_m_s(s, 10) == Approx(drive + 9.8 * 10 / 40.0));
  Prediction p;
  p.periods_simulated = 10;
  p.conveying_velocity_m_s = 0.99 * velocity_bound_m_s(s, 10);
  CHECK_NOTHROW(check_physical_bounds(p, s, "m"));
  p.conveying_velocity_m_s = -1.01 * velocity_bound_m_s(s, 10);
  CHECK_THROWS_WITH(check_physical_bounds(p, s, "m"), Catch::Contains("v_c") && Catch::Contains("free fall"));
  p.conveying_velocity_m_s = 0.0;
  p.extra["layer3_vc_mm_s"] = -1.01e3 * velocity_bound_m_s(s, 10);
  CHECK_THROWS_WITH(check_physical_bounds(p, s, "m"), Catch::Contains("layer3_vc_mm_s"));
  p.extra.clear();
  p.extra["events"] = 1e9;  // not a velocity: no bound but finiteness
  CHECK_NOTHROW(check_physical_bounds(p, s, "m"));
  p.standard_error_m_s = std::numeric_limits<double>::quiet_NaN();
  CHECK_THROWS_WITH(check_physical_bounds(p, s, "m"), Catch::Contains("not finite"));
  p.standard_error_m_s = 0.0;
  p.stick_fraction = 1.0 + 1e-9;
  CHECK_THROWS_WITH(check_physical_bounds(p, s, "m"), Catch::Contains("stick fraction"));
}

TEST_CASE("every model answers inside the physical bounds over drives, planets and bed depths", "[models][bounds]") {
  PredictOptions o;
  o.max_periods = 120;
  for (const auto& m : all_models()) {
    for (const double g : {9.8, 3.71, 1.62})
      for (const double a_mm : {0.1, 0.4, 1.0})
        for (const double f : {20.0, 45.0, 70.0})
          for (const double depth_mm : {0.0, 0.6, 3.0}) {
            INFO(m->name() << " g " << g << " A " << a_mm << " f " << f << " depth " << depth_mm);
            Scenario s = test::at(a_mm, f);
            s.environment.gravity_m_s2 = g;
            s.environment.planet = "custom";
            s.bed.depth_m = depth_mm * 1e-3;
            // check_physical_bounds runs inside predict: a throw is a broken bound.
            Prediction p;
            REQUIRE_NOTHROW(p = m->predict(s, {}, o));
            CHECK(std::abs(p.conveying_velocity_m_s) <= velocity_bound_m_s(s, p.periods_simulated));
          }
  }
}
