// The layered model's fin grip (models/fin_grip): the factor by hand, its neutral cases (no
// exponent, a smooth floor, the paper's four-grain fins), a point-mass bed refused, and the
// model's v_c and layers scaled by exactly that factor.
#include <catch2/catch.hpp>

#include <cmath>
#include <string>

#include "core/input_error.hpp"
#include "models/fin_grip.hpp"
#include "models/registry.hpp"

using namespace vibcon;

namespace {

Scenario fins_of_height(double height_mm) {
  Scenario s = paper_scenario();
  s.trough.fins = FinProfile::sawtooth(2.0, 0.5, height_mm * 1e-3);
  return s;
}

}  // namespace

TEST_CASE("the fin grip is (h_F / 4 d)^exponent, 1 with no exponent, on a smooth floor or at four grains") {
  REQUIRE(paper_scenario().bed.particle_diameter_m == Approx(0.1e-3));
  CHECK(fin_grip(fins_of_height(0.5), 0.8) == Approx(std::pow(1.25, 0.8)).epsilon(1e-12));
  CHECK(fin_grip(fins_of_height(0.3), 2.0) == Approx(0.75 * 0.75).epsilon(1e-12));
  CHECK(fin_grip(fins_of_height(0.5), 0.0) == 1.0);
  CHECK(fin_grip(fins_of_height(0.4), 3.0) == Approx(1.0).epsilon(1e-12));
  Scenario smooth = paper_scenario();
  smooth.trough.fins = FinProfile::smooth();
  CHECK(fin_grip(smooth, 2.0) == 1.0);
  // Counted in grains: half the grain size grips like twice the fin height.
  Scenario fine = fins_of_height(0.4);
  fine.bed.particle_diameter_m = 0.05e-3;
  CHECK(fin_grip(fine, 0.7) == Approx(fin_grip(fins_of_height(0.8), 0.7)).epsilon(1e-12));
}

TEST_CASE("a point-mass bed with a fin grip exponent is an InputError") {
  Scenario s = fins_of_height(0.5);
  s.bed.particle_diameter_m = 0.0;
  CHECK_THROWS_AS(fin_grip(s, 0.5), InputError);
  CHECK(fin_grip(s, 0.0) == 1.0);
  CHECK_THROWS_AS(find_model("layered").predict(s, {{"fin_grip_exponent", 0.5}}, {}), InputError);
}

TEST_CASE("a fin grip with the fin body as the bottom layer is an InputError") {
  // The fin body rides the fins' own profile; a grip on top would count their height twice.
  const Model& m = find_model("layered");
  CHECK_THROWS_AS(m.predict(fins_of_height(0.5), {{"fin_body", 1.0}, {"fin_grip_exponent", 0.5}}, {}),
                  InputError);
  CHECK_NOTHROW(m.predict(fins_of_height(0.5), {{"fin_body", 1.0}}, {}));
}

TEST_CASE("layered model: the fin grip scales v_c and every layer by exactly its factor") {
  // Film and throw off (the defaults): the chains depend on the fin angles, not their height,
  // so taller fins change the prediction by the grip alone.
  const Model& m = find_model("layered");
  const double k = 0.9;
  const Prediction base = m.predict(fins_of_height(0.5), {}, {});
  const Prediction tall = m.predict(fins_of_height(0.5), {{"fin_grip_exponent", k}}, {});
  const Prediction low = m.predict(fins_of_height(0.3), {{"fin_grip_exponent", k}}, {});
  REQUIRE(base.conveying_velocity_m_s > 1e-3);
  const double grip = std::pow(1.25, k);
  CHECK(tall.extra.at("fin_grip") == Approx(grip).epsilon(1e-12));
  CHECK(tall.conveying_velocity_m_s == Approx(grip * base.conveying_velocity_m_s).epsilon(1e-9));
  for (int layer = 1; layer <= 3; ++layer) {
    const std::string key = "layer" + std::to_string(layer) + "_vc_mm_s";
    CHECK(tall.extra.at(key) == Approx(grip * base.extra.at(key)).epsilon(1e-9));
  }
  // Taller fins convey faster, as (h_F ratio)^k.
  CHECK(tall.conveying_velocity_m_s / low.conveying_velocity_m_s ==
        Approx(std::pow(0.5 / 0.3, k)).epsilon(1e-9));
  // At the paper's fins the grip changes nothing.
  CHECK(m.predict(fins_of_height(0.4), {{"fin_grip_exponent", k}}, {}).conveying_velocity_m_s ==
        Approx(m.predict(fins_of_height(0.4), {}, {}).conveying_velocity_m_s).epsilon(1e-12));
}
