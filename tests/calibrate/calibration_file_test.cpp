// The calibration file records the range of operating points behind the fit and reads it back;
// a malformed range is refused naming the file and the quantity.
#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>

#include "calibrate/calibration_file.hpp"
#include "calibrate/fit.hpp"
#include "calibrate_test_support.hpp"
#include "core/input_error.hpp"
#include "core/metrics.hpp"
#include "core/text_file.hpp"

using namespace vibcon;
using namespace vibcon::calibrate;
namespace fs = std::filesystem;

namespace {
fs::path write_json(const std::string& name, const nlohmann::json& j) {
  std::string file = "vibcon-calibration-file-";
  file += name;
  file += ".json";
  const fs::path p = fs::temp_directory_path() / file;
  std::ofstream(p) << j.dump(1);
  return p;
}
}  // namespace

TEST_CASE("the calibration file records the fit's range of operating points and reads it back",
          "[calibrate][calibration-file]") {
  const Model& m = find_model("layered");
  FitProblem p;
  p.model = &m;
  p.space = make_parameter_space(m, {"bulk_friction"}, {}, {});
  p.points = test::synthetic_points(m, resolve_parameters(m, {}), {{0.3, 40}, {0.5, 60}}, 1e-4, 3);
  FitSettings s;
  s.starts = 1;
  s.global_evaluations = 10;
  s.local_evaluations = 10;
  const FitResult r = fit(p, s);
  const FitReport rep = analyse_fit(p, r, s);
  Dataset d;
  d.base = paper_scenario();
  const nlohmann::json j = calibration_to_json(p, r, rep, {&d, {}, s});
  const auto& q = j.at("calibrated_range").at("quantities");
  CHECK(q.at("amplitude_mm").at("lower").get<double>() == Approx(0.3));
  CHECK(q.at("amplitude_mm").at("upper").get<double>() == Approx(0.5));
  CHECK(q.at("frequency_hz").at("upper").get<double>() == Approx(60.0));
  CHECK(q.at("vibration_strength").at("upper").get<double>() ==
        Approx(vibration_strength(p.points[1].scenario)));

  const Calibration c = read_calibration(write_json("range", j).string(), m);
  REQUIRE(c.range);
  Scenario inside = p.points[0].scenario, outside = p.points[1].scenario;
  CHECK(outside_calibrated_range(*c.range, inside).empty());
  outside.drive = Drive(0.8e-3, 60.0);
  CHECK_FALSE(outside_calibrated_range(*c.range, outside).empty());

  // Files written before the range was recorded still read, without one.
  nlohmann::json old = j;
  old.erase("calibrated_range");
  CHECK_FALSE(read_calibration(write_json("old", old).string(), m).range);

  nlohmann::json bad = j;
  bad["calibrated_range"]["quantities"]["amplitude_mm"] = {{"lower", 0.6}, {"upper", 0.2}};
  CHECK_THROWS_WITH(read_calibration(write_json("crossed", bad).string(), m),
                    Catch::Matchers::Contains("calibrated_range.amplitude_mm"));
  bad = j;
  bad["calibrated_range"]["quantities"]["fin_pitch_mm"] = {{"lower", 1.0}, {"upper", 2.0}};
  CHECK_THROWS_AS(read_calibration(write_json("unknown", bad).string(), m), InputError);
}

TEST_CASE("a fit in stages holds an earlier calibration's values exactly, an explicit --fix wins",
          "[calibrate][calibration-file]") {
  const Model& m = find_model("layered");
  ParameterValues earlier = resolve_parameters(m, {});
  earlier["bulk_friction"] = 0.23657495877861703;  // not representable in few digits
  earlier["tip_shear_friction"] = 2.601497250254792;
  earlier["floor_drag"] = 3.5584309363378788;
  const std::vector<std::string> free = {"floor_drag", "film_fluidity"};
  const auto fixes = fixes_from(earlier, free, {"tip_shear_friction=3"});
  const ParameterSpace space = make_parameter_space(m, free, {}, fixes);
  REQUIRE(space.free.size() == 2);
  CHECK(space.free[0].name == "floor_drag");  // named free: not held at the earlier value
  CHECK(space.free[1].name == "film_fluidity");
  CHECK(space.fixed.at("bulk_friction") == 0.23657495877861703);  // bit for bit
  CHECK(space.fixed.at("tip_shear_friction") == 3.0);              // the explicit --fix
  CHECK(space.fixed.at("layers") == 3.0);
  // Nothing named free: everything is held, which leaves nothing to fit.
  CHECK_THROWS_AS(make_parameter_space(m, {}, {}, fixes_from(earlier, {}, {})), InputError);
}

TEST_CASE("a calibration file with a retired dimensional parameter is refused with its conversion",
          "[calibrate][calibration-file]") {
  const Model& m = find_model("layered");
  nlohmann::json j = nlohmann::json::parse(read_text_file("data/calibrations/layered.json"));
  CHECK_NOTHROW(read_calibration(write_json("current", j).string(), m));
  // A file written before the chain modulus was scaled names it in Pa: never read as the new one.
  j["parameters"].erase("chain_shear_modulus");
  j["parameters"]["shear_modulus_pa"] = 200.0;
  CHECK_THROWS_WITH(read_calibration(write_json("retired", j).string(), m),
                    Catch::Matchers::Contains("chain_shear_modulus") && Catch::Matchers::Contains("77.07"));
}

TEST_CASE("switches are written as booleans and read as booleans or as 0 / 1", "[calibrate][calibration-file]") {
  const Model& m = find_model("layered");
  const nlohmann::json j = parameters_to_json(m, {{"gentle_throw", 1.0}, {"fin_body", 0.0}, {"layers", 3.0}});
  CHECK(j["gentle_throw"] == true);
  CHECK(j["fin_body"] == false);
  CHECK(j["layers"] == 3.0);
  CHECK(parameters_from_json(m, j, "f") == ParameterValues{{"gentle_throw", 1.0}, {"fin_body", 0.0}, {"layers", 3.0}});
  // Files from before switches were booleans hold 0 and 1.
  CHECK(parameters_from_json(m, {{"gentle_throw", 1.0}}, "f").at("gentle_throw") == 1.0);
  CHECK_THROWS_WITH(parameters_from_json(m, {{"layers", true}}, "f parameters"),
                    Catch::Matchers::Contains("f parameters.layers: must be a number"));
  CHECK_THROWS_WITH(parameters_from_json(m, {{"gentle_throw", "on"}}, "f parameters"),
                    Catch::Matchers::Contains("true or false"));
  // The shipped calibration holds its switches as booleans and reads back to the same values.
  const nlohmann::json shipped = nlohmann::json::parse(read_text_file("data/calibrations/layered.json"));
  CHECK(shipped["parameters"]["gentle_throw"].is_boolean());
  CHECK(read_calibration("data/calibrations/layered.json", m).parameters.at("gentle_throw") == 1.0);
}
