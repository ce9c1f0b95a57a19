// The search engine on analytic problems with known optima, through the same code path the
// conveyor design uses.
#include <catch2/catch.hpp>

#include <cmath>

#include "optimize/search.hpp"

using namespace vibcon;
using Catch::Matchers::WithinAbs;

TEST_CASE("a constrained quadratic reaches its analytic optimum") {
  // max 3 - (x-1)^2 - (y+0.5)^2 subject to x + y <= 0.2: the optimum is the projection of
  // (1, -0.5) on the line, (0.85, -0.65), with value 2.955.
  SearchProblem p;
  p.lower = {-2, -2};
  p.upper = {2, 2};
  p.start = {-1.5, 1.5};
  p.objective = [](const std::vector<double>& x) {
    return 3.0 - (x[0] - 1) * (x[0] - 1) - (x[1] + 0.5) * (x[1] + 0.5);
  };
  p.constraints = {{"line", [](const std::vector<double>& x) { return x[0] + x[1] - 0.2; }}};
  SearchSettings s;
  s.global_evaluations = 2000;
  s.local_evaluations = 400;
  s.relative_x_tolerance = 1e-8;
  const auto r = run_search(p, s);
  REQUIRE(r.feasible);
  CHECK_THAT(r.x[0], WithinAbs(0.85, 2e-3));
  CHECK_THAT(r.x[1], WithinAbs(-0.65, 2e-3));
  CHECK_THAT(r.objective, WithinAbs(2.955, 1e-4));
  REQUIRE(r.active_constraints.size() == 1);
  CHECK(r.active_constraints[0] == "line");
}

TEST_CASE("the global phase escapes local optima") {
  // Rastrigin-type: many local maxima, the global one at (0.3, -0.7) with value 0.
  SearchProblem p;
  p.lower = {-4, -4};
  p.upper = {4, 4};
  p.start = {3.2, 3.1};
  p.objective = [](const std::vector<double>& x) {
    double f = 0.0;
    const double c[2] = {0.3, -0.7};
    for (int i = 0; i < 2; ++i) {
      const double d = x[i] - c[i];
      f -= d * d - std::cos(2 * M_PI * d) + 1.0;
    }
    return f;
  };
  SearchSettings s;
  s.starts = 3;
  s.global_evaluations = 4000;
  const auto r = run_search(p, s);
  CHECK_THAT(r.x[0], WithinAbs(0.3, 1e-2));
  CHECK_THAT(r.x[1], WithinAbs(-0.7, 1e-2));
}

TEST_CASE("the same seed gives the same search") {
  SearchProblem p;
  p.lower = {0, 0};
  p.upper = {1, 1};
  p.start = {0.5, 0.5};
  p.objective = [](const std::vector<double>& x) { return std::sin(7 * x[0]) * std::cos(5 * x[1]); };
  SearchSettings s;
  s.global_evaluations = 300;
  const auto a = run_search(p, s);
  const auto b = run_search(p, s);
  CHECK(a.x == b.x);
  CHECK(a.history.size() == b.history.size());
}
