// The model result's JSON: a prediction read back is the prediction written, and a broken one
// is refused by key.
#include <catch2/catch.hpp>

#include "models/prediction_json.hpp"
#include "models/registry.hpp"
#include "test_support.hpp"

using namespace vibcon;

TEST_CASE("every model's prediction read back from its JSON is the prediction") {
  for (const auto& m : all_models()) {
    INFO(m->name());
    const Prediction p = m->predict(test::at(0.8, 35.0), {}, PredictOptions{});
    const nlohmann::json j = nlohmann::json::parse(to_json(p).dump());  // through the text
    const Prediction back = prediction_from_json(j, "result.json");
    CHECK(to_json(back) == j);
    CHECK(back.state == p.state);
    CHECK(back.steady == p.steady);
    CHECK(back.extra == p.extra);
    CHECK(back.conveying_velocity_m_s == Approx(p.conveying_velocity_m_s).epsilon(1e-15));
  }
}

TEST_CASE("a broken model result is refused by key") {
  const nlohmann::json good = to_json(find_model("single-body").predict(test::at(0.8, 35.0), {}, PredictOptions{}));
  nlohmann::json j = good;
  j.erase("steady");
  CHECK_THROWS_WITH(prediction_from_json(j, "p.json"), Catch::Contains("p.json") && Catch::Contains("\"steady\""));
  j = good;
  j["steady"] = 1;
  CHECK_THROWS_WITH(prediction_from_json(j, "p.json"), Catch::Contains("\"steady\" holds 1"));
  j = good;
  j["flow_state"] = 0;
  CHECK_THROWS_WITH(prediction_from_json(j, "p.json"), Catch::Contains("flow_state 0"));
  j = good;
  j["stick_fraction"] = 1.0000000000000009;
  CHECK_THROWS_WITH(prediction_from_json(j, "p.json"), Catch::Contains("outside [0, 1]"));
  CHECK_THROWS(prediction_from_json(nlohmann::json::array(), "p.json"));
}
