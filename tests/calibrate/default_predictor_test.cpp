// The default predictor comes from the verification record: the registered model with the
// smallest median miss, never a corrected entry or a model this build does not know.
#include <catch2/catch.hpp>

#include "calibrate/default_predictor.hpp"
#include "core/input_error.hpp"

using namespace vibcon;
using namespace vibcon::calibrate;

namespace {
nlohmann::json entry(const std::string& model, double miss, int rows) {
  return {{"model", model}, {"calibration", "c"}, {"median_abs_error_mm_s", miss},
          {"state_agreement_rate", 0.5}, {"rows", nlohmann::json::array_t(rows, nlohmann::json::object())}};
}
}  // namespace

TEST_CASE("the default predictor is the registered model with the smallest median miss", "[calibrate][default-predictor]") {
  nlohmann::json record = {{"models", {entry("single-body", 3.3, 10), entry("layered", 1.4, 10),
                                       entry("oblique", 3.9, 10)}}};
  CHECK(best_verified_predictor(record, "r").model == "layered");
  record["models"][0]["median_abs_error_mm_s"] = 1.0;  // the evidence changes, so does the default
  CHECK(best_verified_predictor(record, "r").model == "single-body");
  // A corrected entry and an unknown model are never the default, however small their miss.
  record["models"].push_back(entry("layered+dem-correction", 0.5, 10));
  record["models"].push_back(entry("future-model", 0.1, 10));
  CHECK(best_verified_predictor(record, "r").model == "single-body");
  // An entry without held-out points proves nothing.
  record["models"].push_back(entry("oblique", 0.2, 0));
  CHECK(best_verified_predictor(record, "r").model == "single-body");
  const auto e = verified_entry(record, "layered", "r");
  REQUIRE(e);
  CHECK(e->median_miss_mm_s == 1.4);
  CHECK(e->points == 10);
  CHECK_FALSE(verified_entry(record, "nothing", "r"));
}

TEST_CASE("a record without a usable model is refused with its name", "[calibrate][default-predictor]") {
  CHECK_THROWS_WITH(best_verified_predictor(nlohmann::json::object(), "rec.json"), Catch::Contains("rec.json"));
  CHECK_THROWS_AS(best_verified_predictor({{"models", nlohmann::json::array()}}, "r"), InputError);
  nlohmann::json bad = {{"models", {entry("layered", 1.0, 3)}}};
  bad["models"][0]["median_abs_error_mm_s"] = nullptr;
  CHECK_THROWS_WITH(best_verified_predictor(bad, "r"), Catch::Contains("median_abs_error_mm_s"));
}

TEST_CASE("the shipped record makes the layered model the default", "[calibrate][default-predictor]") {
  // data/calibrations/verify.json: layered 1.39 mm/s, single body 3.14, oblique 3.78 (README).
  const VerifiedPredictor d = default_predictor();
  CHECK(d.model == "layered");
  CHECK(d.points == 158);
  CHECK(d.median_miss_mm_s == Approx(1.39).margin(0.01));
}
