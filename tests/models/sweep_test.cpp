// Sweeps: grid order, validation before work, and identical results on 1 and 2 threads.
#include <catch2/catch.hpp>

#include "core/input_error.hpp"
#include "models/single_body.hpp"
#include "core/design_variables.hpp"
#include "models/sweep.hpp"

using namespace vibcon;

TEST_CASE("grids expand with the last axis fastest and reject bad values up front") {
  const auto pts = expand_grid(paper_scenario(), {{"amplitude_mm", {0.1, 0.2}},
                                                  {"frequency_hz", {10, 20, 30}}});
  REQUIRE(pts.size() == 6);
  CHECK(pts[1].values == std::vector<double>{0.1, 20});
  CHECK(pts[3].scenario.drive.amplitude_m() == 0.2e-3);
  CHECK_THROWS_AS(expand_grid(paper_scenario(), {{"amplitude_mm", {0.1, -0.2}}}), InputError);
  CHECK_THROWS_AS(expand_grid(paper_scenario(), {{"amplitude", {0.1}}}), InputError);
}

TEST_CASE("a sweep gives the same result on one and two threads") {
  const SingleBodyModel m;
  const auto pts = expand_grid(paper_scenario(), {{"amplitude_mm", {0.3, 0.6, 0.9, 1.2}},
                                                  {"frequency_hz", {30, 50, 70}}});
  const auto one = run_sweep(m, resolve_parameters(m, {}), pts, PredictOptions{}, 1);
  const auto two = run_sweep(m, resolve_parameters(m, {}), pts, PredictOptions{}, 2);
  for (size_t i = 0; i < pts.size(); ++i)
    CHECK(one[i].conveying_velocity_m_s == two[i].conveying_velocity_m_s);
}

TEST_CASE("axis text: ranges and lists and errors") {
  CHECK(parse_axis_values("a", "10:80:5").size() == 15);
  CHECK(parse_axis_values("a", "0.1:1.0:0.1").size() == 10);
  CHECK(parse_axis_values("a", "1,2.5,3") == std::vector<double>{1, 2.5, 3});
  CHECK_THROWS_AS(parse_axis_values("a", "1:0:1"), InputError);
  CHECK_THROWS_AS(parse_axis_values("a", "1:2:0"), InputError);
  CHECK_THROWS_AS(parse_axis_values("a", "x"), InputError);
}
