// Datasets: the shipped paper facts read and say what the paper says; missing or bad fields
// are refused with the field named; a dataset survives writing and reading back; its DEM engine
// is read from its provenance; a file holding the same dataset is known whatever its making stamp.
#include <catch2/catch.hpp>

#include <filesystem>

#include "calibrate/dataset.hpp"
#include "core/data_paths.hpp"
#include "dem/physics_version.hpp"
#include "core/input_error.hpp"
#include "core/scenario_io.hpp"
#include "core/text_file.hpp"

using namespace vibcon;
using namespace vibcon::calibrate;

namespace {
nlohmann::json minimal() {
  return nlohmann::json::parse(R"({"format": "vibcon-dataset", "version": 1, "points": [
    {"id": "a", "source": "dem", "overrides": {"amplitude_mm": 0.4}, "v_c_mm_s": 5.0, "v_c_spread_mm_s": 0.4, "periods": 16}]})");
}
}  // namespace

TEST_CASE("the shipped paper facts encode thresholds on both sides and R_c through core", "[calibrate][dataset]") {
  const Dataset d = read_dataset(data_file("datasets/paper-facts.json").string());
  auto find = [&](const std::string& id) -> const DataPoint& {
    for (const auto& p : d.points) if (p.id == id) return p;
    FAIL("no point " << id);
    throw;
  };
  CHECK(find("amplitude-threshold-below").allowed_states.size() == 2);
  CHECK(find("amplitude-threshold-above").allowed_states == std::vector<FlowState>{FlowState::Conveyed});
  const DataPoint& rc = find("rate-gamma3.9-70hz");
  REQUIRE(rc.rate_per_s);
  // R_c = v_c W h / V_tot, so v_c = R_c V_tot / (W h) = R_c * trough length for the paper's bed.
  CHECK(*rc.velocity_m_s == Approx(0.072 * rc.scenario.trough.length_m).epsilon(1e-9));
  CHECK(conveying_rate_per_s(*rc.velocity_m_s, rc.scenario) == Approx(0.072));
  for (const auto& p : d.points) CHECK((p.source == Source::Experiment || p.note.find("paper") != std::string::npos));
}

TEST_CASE("the sigma of a DEM mean is its spread over sqrt(periods)", "[calibrate][dataset]") {
  const Dataset d = parse_dataset(minimal(), "mem");
  CHECK(d.points[0].velocity_sigma_m_s == Approx(0.1e-3));
}

TEST_CASE("missing or bad fields are refused, naming the point and the field", "[calibrate][dataset]") {
  auto j = minimal();
  j["points"][0].erase("v_c_spread_mm_s");
  CHECK_THROWS_WITH(parse_dataset(j, "mem"), Catch::Contains("(a) v_c_spread_mm_s: missing"));
  j = minimal();
  j["points"][0].erase("source");
  CHECK_THROWS_WITH(parse_dataset(j, "mem"), Catch::Contains("source: missing"));
  j = minimal();
  j["points"][0]["overrides"] = {{"amplitude", 0.4}};
  CHECK_THROWS_WITH(parse_dataset(j, "mem"), Catch::Contains("unknown override"));
  j = minimal();
  j["points"][0].erase("v_c_mm_s");
  CHECK_THROWS_WITH(parse_dataset(j, "mem"), Catch::Contains("observes nothing"));
  j = minimal();
  j["points"][0]["state"] = 4;
  CHECK_THROWS_AS(parse_dataset(j, "mem"), InputError);
  j = minimal();
  j.erase("version");
  CHECK_THROWS_AS(parse_dataset(j, "mem"), InputError);
}

TEST_CASE("a dataset written and read back is the same dataset (same hash of content)", "[calibrate][dataset]") {
  const Dataset a = parse_dataset(minimal(), "mem");
  const Dataset b = parse_dataset(dataset_to_json(a), "mem2");
  const Dataset c = parse_dataset(dataset_to_json(b), "mem3");
  REQUIRE(b.points.size() == 1);
  CHECK(scenario_hash(b.points[0].scenario) == scenario_hash(a.points[0].scenario));
  CHECK(*b.points[0].velocity_m_s == Approx(*a.points[0].velocity_m_s));
  CHECK(b.hash == c.hash);
}

TEST_CASE("the DEM engine of a dataset comes from its provenance", "[calibrate][dataset]") {
  nlohmann::json j = minimal();
  CHECK(dataset_dem_engine(parse_dataset(j, "mem")).empty());  // not from a campaign
  CHECK(dataset_dem_engine(read_dataset(data_file("datasets/paper-facts.json").string())).empty());
  // A campaign's dataset made before engines were recorded.
  j["provenance"] = {{"campaign", "c.toml"}};
  CHECK(dataset_dem_engine(parse_dataset(j, "mem")) == "embedded");
  // The shipped reference dataset names the embedded engine and its physics version.
  CHECK(dataset_dem_engine(read_dataset(data_file("datasets/reference-dem.json").string())) ==
        std::string("embedded ") + dem::physics_version);
  j["provenance"] = {{"campaign", "c.toml"}, {"engine", "liggghts"}, {"engine_version", "LIGGGHTS-PUBLIC 3.8.0"}};
  CHECK(dataset_dem_engine(parse_dataset(j, "mem")) == "liggghts LIGGGHTS-PUBLIC 3.8.0");
}

TEST_CASE("a dataset file holds the same dataset whatever its making stamp, and not another", "[calibrate][dataset]") {
  const std::filesystem::path path = std::filesystem::temp_directory_path() / "vibcon-dataset-holds.json";
  std::filesystem::remove(path);
  nlohmann::json j = minimal();
  j["provenance"] = {{"created_utc", "2026-01-01T00:00:00Z"}, {"commit", "aaaa"}};
  CHECK_FALSE(dataset_file_holds(path.string(), j));  // no file yet
  write_file_atomically(path, j.dump(2));
  nlohmann::json remade = j;
  remade["provenance"] = {{"created_utc", "2026-06-01T00:00:00Z"}, {"commit", "bbbb"}};
  CHECK(dataset_file_holds(path.string(), remade));
  CHECK(dataset_content_hash(remade) == parse_dataset(j, "mem").hash);
  nlohmann::json other = remade;
  other["points"][0]["v_c_mm_s"] = 5.5;
  CHECK_FALSE(dataset_file_holds(path.string(), other));
  // Other DEM settings in the provenance are another dataset, even with the same points.
  nlohmann::json resettled = remade;
  resettled["provenance"]["dem_settings"] = {{"periodic", true}};
  CHECK_FALSE(dataset_file_holds(path.string(), resettled));
  write_file_atomically(path, "not json");
  CHECK_FALSE(dataset_file_holds(path.string(), j));
  std::filesystem::remove(path);
}
