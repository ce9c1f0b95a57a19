// The fit recovers known parameters from data a model made (plus seeded noise) within the
// uncertainty it reports, and a point with a huge spread barely moves it.
#include <catch2/catch.hpp>

#include <cmath>

#include "calibrate/fit.hpp"
#include "calibrate/uncertainty.hpp"
#include "calibrate_test_support.hpp"
#include "core/input_error.hpp"

using namespace vibcon;
using namespace vibcon::calibrate;

namespace {

// The layered model at a few operating points where v_c moves smoothly with the bulk friction.
const std::vector<std::pair<double, double>> operating_points = {
    {0.3, 40}, {0.4, 40}, {0.5, 40}, {0.3, 50}, {0.4, 50}, {0.6, 35}};

FitProblem problem_for(std::vector<DataPoint> points) {
  const Model& m = find_model("layered");
  FitProblem p;
  p.model = &m;
  p.space = make_parameter_space(m, {"bulk_friction"}, {}, {});
  p.points = std::move(points);
  p.objective.velocity_floor_m_s = 1e-9;  // the synthetic sigma is the whole uncertainty
  return p;
}

FitSettings small_budget() {
  FitSettings s;
  s.starts = 1;
  s.global_evaluations = 25;
  s.local_evaluations = 30;
  s.seed = 7;
  return s;
}

}  // namespace

TEST_CASE("recovery: synthetic layered-model data are fitted back within the reported uncertainty",
          "[calibrate][fit]") {
  const Model& m = find_model("layered");
  const double truth = 0.4;
  const double sigma = 0.05e-3;
  auto points = test::synthetic_points(m, resolve_parameters(m, {{"bulk_friction", truth}}), operating_points, sigma, 11);
  const FitProblem p = problem_for(points);
  const FitSettings s = small_budget();
  const FitResult r = fit(p, s);
  const FitReport rep = analyse_fit(p, r, s);
  REQUIRE(rep.estimates.size() == 1);
  const auto& e = rep.estimates[0];
  INFO("fitted " << e.value << " +- " << e.standard_error << ", truth " << truth);
  REQUIRE(std::isfinite(e.standard_error));
  CHECK(e.standard_error > 0.0);
  CHECK(std::abs(e.value - truth) <= 3.0 * e.standard_error);
  // The default (bulk_friction 0.65) lies far outside that band: the test can fail.
  CHECK(std::abs(0.65 - truth) > 3.0 * e.standard_error);
  CHECK(rep.r_squared > 0.9);
}

TEST_CASE("a parameter the data do not see is named and leaves the uncertainty of the others intact",
          "[calibrate][fit]") {
  // Every point lies below the film's onset (fixed at a fin lift of 10), so the film's fluidity moves
  // no residual: it alone is unidentifiable, and bulk_friction keeps its standard error.
  const Model& m = find_model("layered");
  const double truth = 0.4;
  auto points = test::synthetic_points(m, resolve_parameters(m, {{"bulk_friction", truth}}),
                                       operating_points, 0.05e-3, 11);
  FitProblem p = problem_for(points);
  p.space = make_parameter_space(m, {"bulk_friction", "film_fluidity"}, {},
                                 {"film_onset_lift=10"});
  const FitSettings s = small_budget();
  const FitReport rep = analyse_fit(p, fit(p, s), s);
  REQUIRE(rep.unidentifiable == std::vector<std::string>{"film_fluidity"});
  REQUIRE(rep.estimates.size() == 2);
  CHECK(std::isnan(rep.estimates[1].standard_error));
  const auto& e = rep.estimates[0];
  REQUIRE(std::isfinite(e.standard_error));
  CHECK(std::abs(e.value - truth) <= 3.0 * e.standard_error);
  CHECK(std::isfinite(rep.loo_rms_error_m_s));
}

TEST_CASE("a point with a huge spread barely moves the fit but the same point with a small one does",
          "[calibrate][fit]") {
  const Model& m = find_model("layered");
  const auto truth = resolve_parameters(m, {{"bulk_friction", 0.4}});
  const double sigma = 0.05e-3;
  auto points = test::synthetic_points(m, truth, operating_points, sigma, 5);
  const FitSettings s = small_budget();
  const double clean = fit(problem_for(points), s).values.at("bulk_friction");

  DataPoint outlier = test::dem_point("outlier", 0.45, 45);
  outlier.velocity_m_s = 30e-3;  // far above anything the model gives there
  auto with_outlier = [&](double spread) {
    auto pts = points;
    outlier.velocity_spread_m_s = outlier.velocity_sigma_m_s = spread;
    pts.push_back(outlier);
    return fit(problem_for(pts), s).values.at("bulk_friction");
  };
  const double loose = with_outlier(1.0);     // 1000 mm/s
  const double tight = with_outlier(sigma);
  INFO("clean " << clean << ", huge spread " << loose << ", small spread " << tight);
  CHECK(std::abs(loose - clean) < 0.01);
  CHECK(std::abs(tight - clean) > 10.0 * std::abs(loose - clean));
}

TEST_CASE("parameter space refuses an empty free set and bounds that exclude the default", "[calibrate][fit]") {
  const Model& layered = find_model("layered");
  CHECK_THROWS_AS(make_parameter_space(layered, {"layers"}, {}, {}), InputError);
  CHECK_THROWS_AS(make_parameter_space(find_model("single-body"), {}, {},
                                       {"friction_factor=1", "restitution=0"}),
                  InputError);
  CHECK_THROWS_WITH(make_parameter_space(find_model("single-body"), {"friction_factor"},
                                         {"friction_factor=1.5:2.0"}, {}),
                    Catch::Contains("must hold the default"));
  CHECK_THROWS_AS(make_parameter_space(find_model("single-body"), {"no_such"}, {}, {}), InputError);
  const auto ok = make_parameter_space(layered, {}, {}, {});
  for (const auto& f : ok.free) CHECK(f.name != "layers");  // whole numbers stay fixed
  CHECK(ok.fixed.at("layers") == 3.0);
}

TEST_CASE("the fit is reproducible: same data and seed, same result", "[calibrate][fit]") {
  const Model& m = find_model("layered");
  auto points = test::synthetic_points(m, resolve_parameters(m, {{"bulk_friction", 1.2}}), operating_points, 0.1e-3, 3);
  FitSettings s = small_budget();
  s.starts = 2;
  const auto a = fit(problem_for(points), s), b = fit(problem_for(points), s);
  CHECK(a.values.at("bulk_friction") == b.values.at("bulk_friction"));
  CHECK(a.cost == b.cost);
}
