// Golden outputs: every registered model, under its shipped calibration (its declared defaults
// where it ships none), at fixed operating points, against the table in
// golden/model_predictions.json. A change in any model's answer then shows in the diff as a
// decision, not as an accident. To record a deliberate change, run
//   VIBCON_WRITE_GOLDEN=tests/calibrate/golden/model_predictions.json build/tests/calibrate/calibrate_tests "[golden]"
// from the repository root and commit the new table with the change that made it.
#include <catch2/catch.hpp>

#include <cmath>
#include <cstdlib>
#include <string>

#include "calibrate/calibration_file.hpp"
#include "calibrate/point_overrides.hpp"
#include "core/scenario.hpp"
#include "core/text_file.hpp"
#include "core/units.hpp"
#include "models/prediction_json.hpp"
#include "models/registry.hpp"

using namespace vibcon;

namespace {

const char* golden_path = "tests/calibrate/golden/model_predictions.json";

// The paper's DEM and experiment points, a thrown bed, a thin and a deep bed, the Moon.
const nlohmann::json points = nlohmann::json::parse(R"([
  {"amplitude_mm": 0.4, "frequency_hz": 40.0},
  {"amplitude_mm": 0.2, "frequency_hz": 25.0},
  {"amplitude_mm": 0.2, "frequency_hz": 50.0},
  {"amplitude_mm": 0.2, "frequency_hz": 70.0},
  {"amplitude_mm": 0.8, "frequency_hz": 35.0},
  {"amplitude_mm": 0.6, "frequency_hz": 65.0},
  {"amplitude_mm": 0.4, "frequency_hz": 40.0, "bed_depth_mm": 0.6},
  {"amplitude_mm": 0.4, "frequency_hz": 40.0, "bed_depth_mm": 1.2},
  {"amplitude_mm": 0.4, "frequency_hz": 40.0, "gravity_m_s2": 1.62}
])");

nlohmann::json prediction_row(const Model& m, const ParameterValues& values, const nlohmann::json& overrides) {
  const Scenario s = calibrate::apply_overrides(paper_scenario(), overrides, "golden");
  return {{"overrides", overrides}, {"prediction", to_json(m.predict(s, values, PredictOptions{}))}};
}

nlohmann::json current_table() {
  nlohmann::json table = nlohmann::json::object();
  for (const auto& m : all_models()) {
    const auto cal = calibrate::shipped_calibration(*m);
    const ParameterValues values = cal ? cal->parameters : ParameterValues{};
    nlohmann::json rows = nlohmann::json::array();
    for (const auto& o : points) rows.push_back(prediction_row(*m, values, o));
    table[m->name()] = {{"calibration", cal ? cal->label : "defaults"}, {"predictions", rows}};
  }
  return table;
}

}  // namespace

TEST_CASE("every model under its shipped calibration gives the recorded answers", "[calibrate][golden]") {
  const nlohmann::json now = current_table();
  if (const char* out = std::getenv("VIBCON_WRITE_GOLDEN"); out && *out) {
    write_file_atomically(out, now.dump(2) + "\n");
    WARN("wrote " << out);
    return;
  }
  const nlohmann::json golden = nlohmann::json::parse(read_text_file(golden_path));
  // A new model needs its rows recorded; a removed one leaves stale rows.
  REQUIRE(golden.size() == now.size());
  for (const auto& [model, entry] : now.items()) {
    INFO(model);
    REQUIRE(golden.contains(model));
    CHECK(golden[model]["calibration"] == entry["calibration"]);
    const auto& want = golden[model]["predictions"];
    const auto& got = entry["predictions"];
    REQUIRE(want.size() == got.size());
    for (size_t i = 0; i < got.size(); ++i) {
      INFO(got[i]["overrides"].dump());
      CHECK(want[i]["overrides"] == got[i]["overrides"]);
      // Through the one reader: the recorded table is a file of model results.
      const Prediction w = prediction_from_json(want[i]["prediction"], golden_path);
      const Prediction g = prediction_from_json(got[i]["prediction"], "now");
      // Bit-for-bit on one machine; the margin only absorbs another compiler's last digits.
      auto close = [](double a, double b) { return std::abs(a - b) <= 1e-9 * std::abs(a) + 1e-12; };
      CHECK(close(w.conveying_velocity_m_s, g.conveying_velocity_m_s));
      CHECK(close(w.standard_error_m_s, g.standard_error_m_s));
      CHECK(close(w.conveying_rate_per_s, g.conveying_rate_per_s));
      CHECK(close(w.stick_fraction, g.stick_fraction));
      CHECK(close(w.tips_crossed_per_period, g.tips_crossed_per_period));
      CHECK(w.state == g.state);
      CHECK(w.steady == g.steady);
      CHECK(w.periods_simulated == g.periods_simulated);
      CHECK(w.confined == g.confined);
      REQUIRE(w.extra.size() == g.extra.size());
      for (const auto& [key, value] : w.extra) {
        INFO(key);
        REQUIRE(g.extra.count(key) == 1);
        CHECK(close(value, g.extra.at(key)));
      }
    }
  }
}
