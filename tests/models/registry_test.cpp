// Properties every registered model must have (looped over the registry, so a new model is
// checked without a new test): State 1 below onset, no transport on a smooth level floor,
// finite outputs, declared parameters whose defaults lie inside their bounds.
#include <catch2/catch.hpp>

#include <cmath>

#include "core/input_error.hpp"
#include "models/registry.hpp"
#include "test_support.hpp"

using namespace vibcon;

TEST_CASE("every model declares sane free parameters") {
  for (const auto& m : all_models()) {
    INFO(m->name());
    for (const auto& p : m->parameters()) {
      CHECK(p.lower < p.upper);
      CHECK(p.default_value >= p.lower);
      CHECK(p.default_value <= p.upper);
      CHECK_FALSE(p.unit.empty());
    }
    CHECK_THROWS_AS(resolve_parameters(*m, {{"no_such_parameter", 1.0}}), InputError);
  }
}

TEST_CASE("every model: State 1 far below onset and no drift on a smooth level floor") {
  PredictOptions o;
  for (const auto& m : all_models()) {
    INFO(m->name());
    const auto quiet = m->predict(test::at(0.02, 40.0), {}, o);
    CHECK(quiet.state == FlowState::Stationary);
    CHECK(std::isfinite(quiet.conveying_velocity_m_s));
    Scenario level = test::at(0.4, 40.0, 0.0);
    level.trough.fins = FinProfile::smooth();
    // Symmetry holds without normal motion: a model that owns the trough's modal Z (oblique)
    // runs it here with its coupling switched off.
    ParameterValues no_normal_motion;
    for (const auto& p : m->parameters())
      if (p.name == "coupling") no_normal_motion[p.name] = 0.0;
    const auto flat = m->predict(level, no_normal_motion, o);
    // Symmetry: no direction is preferred; the residue is the integration tolerance.
    CHECK(std::abs(flat.conveying_velocity_m_s) < 1e-5 * level.drive.amplitude_m() * level.drive.omega());
  }
}

TEST_CASE("unknown model names list the known ones") {
  CHECK_THROWS_WITH(find_model("singlebody"), Catch::Matchers::Contains("single-body"));
}
