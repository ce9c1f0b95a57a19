// Verification arithmetic: a model checked against its own predictions has no error and agrees
// everywhere; a known offset shows up as that error, outside the goal and the DEM's noise; the
// goal's bound is max(20 %, 0.5 mm/s).
#include <catch2/catch.hpp>

#include <cmath>

#include "calibrate/verify.hpp"
#include "core/input_error.hpp"
#include "core/metrics.hpp"
#include "calibrate_test_support.hpp"

using namespace vibcon;
using namespace vibcon::calibrate;

namespace {
const std::vector<std::pair<double, double>> drives = {{0.2, 40}, {0.4, 40}, {0.4, 50}, {0.3, 60}};

// The layered model's own predictions at the drives as DEM points, mean known to 0.1 mm/s.
std::vector<DataPoint> own_predictions(const Model& m, const ParameterValues& p) {
  auto points = test::synthetic_points(m, p, drives, 0.0, 1);
  for (auto& d : points) d.velocity_spread_m_s = 0.1e-3;
  return points;
}
}  // namespace

TEST_CASE("verify: a model against its own predictions has no error and agrees everywhere",
          "[calibrate][verify]") {
  const Model& m = find_model("layered");
  const ParameterValues p = resolve_parameters(m, {});
  const VerifySummary s = verify_model(m, p, "test", own_predictions(m, p), PredictOptions{});
  REQUIRE(s.rows.size() == drives.size());
  for (const auto& r : s.rows) {
    CHECK(r.error_m_s == 0.0);
    CHECK(r.within_goal);
    CHECK(r.within_noise);
    CHECK(r.state_ok);
    CHECK(r.model_time_s > 0.0);
  }
  CHECK(s.median_abs_error_m_s == 0.0);
  CHECK(s.within_goal_rate == 1.0);
  CHECK(s.state_agreement_rate == 1.0);
}

TEST_CASE("verify: a known offset is the error, outside the goal and the noise", "[calibrate][verify]") {
  const Model& m = find_model("layered");
  const ParameterValues p = resolve_parameters(m, {});
  auto points = test::synthetic_points(m, p, drives, 0.0, 1);
  // DEM 1 mm/s above the model, mean known to 0.1 mm/s (spread 0.4 over 16 periods).
  for (auto& d : points) {
    *d.velocity_m_s += 1e-3;
    d.velocity_spread_m_s = 0.4e-3;
    d.periods = 16;
  }
  const VerifySummary s = verify_model(m, p, "test", points, PredictOptions{});
  for (const auto& r : s.rows) {
    CHECK(r.error_m_s == Approx(-1e-3).epsilon(1e-9));
    CHECK(r.dem_standard_error_m_s == Approx(0.1e-3));
    CHECK_FALSE(r.within_noise);
    CHECK(r.within_goal == (std::abs(r.dem_m_s) >= 5e-3));
  }
  CHECK(s.median_abs_error_m_s == Approx(1e-3).epsilon(1e-9));
  CHECK(s.worst_abs_error_m_s == Approx(1e-3).epsilon(1e-9));
  CHECK(s.within_noise_rate == 0.0);
}

TEST_CASE("verify: the goal is 20 % of the DEM value or 0.5 mm/s, whichever is larger",
          "[calibrate][verify]") {
  CHECK(within_goal(1.45e-3, 1.0e-3));
  CHECK_FALSE(within_goal(1.55e-3, 1.0e-3));
  CHECK(within_goal(-9.9e-3, -12.0e-3));   // 2.1 <= 2.4
  CHECK_FALSE(within_goal(-9.5e-3, -12.0e-3));
  CHECK(within_goal(0.0, 0.4e-3));
}

TEST_CASE("verify by Gamma: each band summarises its own points, empty bands left out",
          "[calibrate][verify]") {
  const Model& m = find_model("layered");
  const ParameterValues p = resolve_parameters(m, {});
  // Gamma 1.29, 2.58, 4.03, 4.35.
  auto points = own_predictions(m, p);
  // The DEM of the two strong drives lies 5 mm/s off the model: only the upper band misses.
  for (size_t i = 2; i < points.size(); ++i) *points[i].velocity_m_s += 5e-3;
  const VerifySummary s = verify_model(m, p, "test", points, PredictOptions{});
  CHECK(s.rows[1].gamma == Approx(vibration_strength(points[1].scenario)));
  const auto bands = by_gamma(s, {1.0, 2.0, 3.0});
  REQUIRE(bands.size() == 3);  // [0, 1) holds no point
  CHECK(bands[0].lower == 1.0);
  CHECK(bands[0].upper == 2.0);
  CHECK(bands[0].summary.rows.size() == 1);
  CHECK(bands[1].summary.rows.size() == 1);
  CHECK(bands[2].lower == 3.0);
  CHECK(std::isinf(bands[2].upper));
  REQUIRE(bands[2].summary.rows.size() == 2);
  CHECK(bands[0].summary.within_goal_rate == 1.0);
  CHECK(bands[0].summary.median_abs_error_m_s == 0.0);
  CHECK(bands[2].summary.within_goal_rate == 0.0);
  CHECK(bands[2].summary.median_abs_error_m_s == Approx(5e-3));
  CHECK(s.within_goal_rate == 0.5);
  CHECK(by_gamma(s, {}).size() == 1);
  CHECK_THROWS_AS(by_gamma(s, {3.0, 2.0}), InputError);
  CHECK_THROWS_AS(by_gamma(s, {0.0}), InputError);
  CHECK_THROWS_AS(by_gamma(s, {NAN}), InputError);
}
