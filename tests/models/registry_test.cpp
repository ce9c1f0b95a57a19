// Properties every registered model must have (looped over the registry, so a new model is
// checked without a new test): State 1 below onset, no transport on a smooth level floor,
// finite outputs, declared parameters whose defaults lie inside their bounds.
#include <catch2/catch.hpp>

#include <cmath>
#include <utility>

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

TEST_CASE("every model: recording a trajectory leaves the answer bit for bit as it is") {
  // Chaotic and periodic points on Earth, the Moon and Mars: where the body bounces, any
  // change in the integration (an extra stop for an output sample) shows at once.
  struct Point {
    double amplitude_mm, frequency_hz, gravity_m_s2;
  };
  const Point points[] = {{0.4, 40.0, 9.8}, {0.4, 40.0, 1.62}, {1.0, 40.0, 3.71}, {0.8, 35.0, 9.8},
                          {0.6, 65.0, 9.8}, {0.2, 70.0, 9.8}};
  for (const auto& m : all_models()) {
    for (const Point& pt : points) {
      INFO(m->name() << " at A " << pt.amplitude_mm << " mm, f " << pt.frequency_hz << " Hz, g " << pt.gravity_m_s2);
      Scenario s = test::at(pt.amplitude_mm, pt.frequency_hz);
      s.environment.gravity_m_s2 = pt.gravity_m_s2;
      PredictOptions plain;
      PredictOptions recorded;
      recorded.record_trajectory = true;
      const Prediction a = m->predict(s, {}, plain);
      const Prediction b = m->predict(s, {}, recorded);
      CHECK(a.trajectory.rows.empty());
      CHECK_FALSE(b.trajectory.rows.empty());
      CHECK(a.conveying_velocity_m_s == b.conveying_velocity_m_s);
      CHECK(a.standard_error_m_s == b.standard_error_m_s);
      CHECK(a.periods_simulated == b.periods_simulated);
      CHECK(a.steady == b.steady);
      CHECK(a.state == b.state);
      CHECK(a.extra == b.extra);
    }
  }
}

TEST_CASE("every model's capabilities are what it does") {
  PredictOptions o;
  const Scenario s = test::at(0.4, 40.0);
  for (const auto& m : all_models()) {
    INFO(m->name());
    const ModelCapabilities c = m->capabilities();
    const Prediction p = m->predict(s, {}, o);
    // Layers reported: the count and each layer's figures, and nothing of the kind otherwise.
    CHECK(p.extra.count("layers") == (c.reports_layers ? 1u : 0u));
    if (c.reports_layers) {
      const int n = static_cast<int>(p.extra.at("layers"));
      REQUIRE(n >= 1);
      for (int k = 1; k <= n; ++k)
        for (const char* what : {"_vc_mm_s", "_vp_mean_abs_mm_s", "_lag_deg", "_lag_ms"})
          CHECK(p.extra.count("layer" + std::to_string(k) + what) == 1);
    }
    // A model whose normal motion is its own bending mode's cannot take a fixed one as well;
    // every other model answers to the fixed one (at a point where every model conveys).
    const Scenario moving = test::at(1.0, 40.0);
    Scenario fixed_normal = moving;
    fixed_normal.drive = Drive(moving.drive.amplitude_m(), moving.drive.frequency_hz(), NormalMotion{0.1, 0.0});
    if (c.own_trough_mode)
      CHECK_THROWS_AS(m->predict(fixed_normal, {}, o), InputError);
    else
      CHECK(m->predict(fixed_normal, {}, o).conveying_velocity_m_s != m->predict(moving, {}, o).conveying_velocity_m_s);
  }
}

TEST_CASE("whole numbers and switches take only their values, and switches read on and off") {
  const Model& layered = find_model("layered");
  CHECK_THROWS_WITH(resolve_parameters(layered, {{"layers", 2.5}}), Catch::Contains("whole number in [1, 20]"));
  CHECK_THROWS_WITH(resolve_parameters(layered, {{"gentle_throw", 0.5}}), Catch::Contains("is a switch"));
  CHECK(resolve_parameters(layered, {{"gentle_throw", 1.0}}).at("gentle_throw") == 1.0);
  const FreeParameter throw_switch = find_parameter(layered, "gentle_throw", "--param");
  REQUIRE(throw_switch.kind == ParameterKind::Switch);
  CHECK_FALSE(throw_switch.fitted());
  CHECK(parse_parameter_value(throw_switch, "on", "--param") == 1.0);
  CHECK(parse_parameter_value(throw_switch, "true", "--param") == 1.0);
  CHECK(parse_parameter_value(throw_switch, "off", "--param") == 0.0);
  CHECK(parse_parameter_value(throw_switch, "0", "--param") == 0.0);
  CHECK_THROWS_WITH(parse_parameter_value(throw_switch, "yes", "--param gentle_throw"),
                    Catch::Contains("--param gentle_throw") && Catch::Contains("on, off, true, false, 1 or 0"));
  // A number takes no words.
  CHECK_THROWS_AS(parse_parameter_value(find_parameter(layered, "layers", "--param"), "on", "--param layers"),
                  InputError);
  CHECK_THROWS_WITH(find_parameter(layered, "no_such", "--param"), Catch::Contains("gentle_throw"));
}

TEST_CASE("every model: an orbit found from the second period is the one a long warm-up finds") {
  // Two equal period ends of a system forced with the drive's period repeat in every later
  // period, so testing from the second period must not stop on a transient: with eight periods
  // of warm-up first, every periodic answer is the same to the orbit test's tolerance.
  PredictOptions early, late;
  early.min_periods = 2;
  late.min_periods = 8;
  for (const auto& m : all_models()) {
    INFO(m->name());
    for (const auto& [amplitude_mm, frequency_hz] : {std::pair{0.4, 40.0}, std::pair{0.2, 50.0}, std::pair{0.6, 30.0}, std::pair{0.6, 50.0}}) {
      INFO(amplitude_mm << " mm, " << frequency_hz << " Hz");
      const Prediction a = m->predict(test::at(amplitude_mm, frequency_hz), {}, early);
      if (a.steady_period_multiple == 0) continue;  // not periodic: the block test decides
      const Prediction b = m->predict(test::at(amplitude_mm, frequency_hz), {}, late);
      CHECK(b.steady_period_multiple > 0);
      CHECK(a.conveying_velocity_m_s == Approx(b.conveying_velocity_m_s).margin(1e-8));
      CHECK(a.periods_simulated <= b.periods_simulated);
    }
  }
}
