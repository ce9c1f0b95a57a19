// Conveyor design optimisation on the single-body model: the optimum beats a brute-force grid
// of the same space, constraints hold there, fixed variables stay fixed, bad designs are refused.
#include <catch2/catch.hpp>

#include <algorithm>

#include "core/input_error.hpp"
#include "models/single_body.hpp"
#include "optimize/design.hpp"

using namespace vibcon;

namespace {

const SingleBodyModel model;

DesignProblem small_problem() {
  DesignProblem p;
  p.base = paper_scenario();
  p.model = &model;
  p.parameters = resolve_parameters(model, {});
  p.variables = {{"amplitude_mm", 0.85, 1.05, {}}, {"frequency_hz", 45.0, 55.0, {}},
                 {"tan_alpha", 2.0, 2.0, 2.0},     {"incline_deg", 5.0, 5.0, 5.0}};
  p.constraints.max_gamma = 12.0;
  p.constraints.max_amplitude_mm = 1.1;
  return p;
}

SearchSettings quick() {
  SearchSettings s;
  s.global_evaluations = 150;
  s.local_evaluations = 40;
  return s;
}

}  // namespace

TEST_CASE("the optimum is at least as good as every point of a brute-force grid") {
  const DesignProblem p = small_problem();
  const DesignResult r = optimize_design(p, quick());
  REQUIRE(r.feasible);
  double best_grid = 0.0;
  for (double a = 0.85; a <= 1.05 + 1e-9; a += 0.05)
    for (double f = 45.0; f <= 55.0 + 1e-9; f += 2.5) {
      const std::map<std::string, double> v = {{"amplitude_mm", a}, {"frequency_hz", f}};
      bool feasible = true;
      for (const auto& [name, g] : design_constraint_values(p, v)) feasible = feasible && g <= 0.0;
      if (feasible) best_grid = std::max(best_grid, evaluate_design(p, v));
    }
  INFO("optimum " << r.optimum.objective << ", best grid point " << best_grid);
  CHECK(best_grid > 0.0);
  CHECK(r.optimum.objective >= best_grid * (1.0 - 1e-9));
  CHECK(r.optimum.objective > r.baseline.objective);
}

TEST_CASE("constraints hold at the optimum and fixed variables stay fixed") {
  DesignProblem p = small_problem();
  p.constraints.max_amplitude_mm = 0.95;  // binds: more amplitude conveys faster here
  const DesignResult r = optimize_design(p, quick());
  REQUIRE(r.feasible);
  for (const auto& [name, g] : design_constraint_values(p, r.optimum.values)) {
    INFO(name);
    CHECK(g <= 1e-9);
  }
  CHECK(r.optimum.values.at("tan_alpha") == 2.0);
  CHECK(r.optimum.values.at("incline_deg") == 5.0);
  CHECK(r.optimum.scenario.trough.fins.tan_alpha() == 2.0);
  CHECK(r.optimum.prediction.state == FlowState::Conveyed);
  for (const auto& e : r.search.history) CHECK(e.x.size() == 2);  // only the free ones move
}

TEST_CASE("bad designs are refused before any search") {
  DesignProblem p = small_problem();
  p.variables[0] = {"amplitude_mm", 1.0, 0.5, {}};
  CHECK_THROWS_WITH(validate_design(p), Catch::Matchers::Contains("lower bound"));
  p = small_problem();
  p.variables[2] = {"tan_alpha", 1.0, 3.0, 3.5};
  CHECK_THROWS_WITH(validate_design(p), Catch::Matchers::Contains("outside its bounds"));
  p = small_problem();
  p.constraints.max_amplitude_mm = 0.5;
  CHECK_THROWS_WITH(validate_design(p), Catch::Matchers::Contains("max_amplitude_mm"));
  p = small_problem();
  p.constraints.min_incline_deg = 8.0;
  CHECK_THROWS_WITH(validate_design(p), Catch::Matchers::Contains("min_incline_deg"));
  p = small_problem();
  p.variables.push_back({"fin_pitch_mm", 0.1, 1.0, {}});
  CHECK_THROWS_AS(validate_design(p), InputError);
  CHECK_THROWS_AS(parse_design_objective("speed"), InputError);
}
