// The DEM result's one writer and one reader: a result read back is the result written, a
// broken file is refused by file and key, results older than a key read with its default, and
// the per-period statistics by hand.
#include <catch2/catch.hpp>

#include <cmath>
#include <filesystem>

#include "core/text_file.hpp"
#include "dem/period_stats.hpp"
#include "dem/result.hpp"

using namespace vibcon;
using namespace vibcon::dem;
namespace fs = std::filesystem;

namespace {

fs::path fresh_dir(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / ("vibcon_result_test_" + name);
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

// Every field away from its default, so a field the writer or the reader forgets shows.
DemResult full_result(bool liggghts) {
  DemResult r;
  r.engine = liggghts ? liggghts_engine_name : embedded_engine_name;
  r.engine_version = liggghts ? "LIGGGHTS-PUBLIC 3.8.0" : "0.1.0";
  r.measure({0.5e-3, -1.25e-3, 2.0e-3, 3.5e-3}, 1);
  r.vibration_strength = 3.9;
  r.vibrated_time_s = 0.3;
  r.particles_initial = 1500;
  r.particles_final = 1490;
  r.discharged_particles = 10;
  r.discharged_mass_kg = 2.5e-6;
  r.steps = 123456789012ULL;
  r.time_step_s = 3.1e-7;
  r.rayleigh_time_step_s = 1.5e-6;
  r.wall_time_s = 42.5;
  r.particle_steps_per_s = 1.4e7;
  r.threads = 2;
  r.bond_number = 0.75;
  r.settled_from = "/cache/settled/abc.bin";
  r.settle_time_s = 0.21;
  r.settle_kinetic_energy_ratio = 4e-3;
  r.repose_angle_deg = 31.5;
  r.settle_wall_time_s = 12.25;
  r.dem_settings = {{"transient_periods", 1}};
  r.scenario = {{"name", "paper"}};
  r.provenance = {{"version", "0.1.0"}, {"seed", 7}};
  if (liggghts) r.liggghts = LiggghtsRunFacts{4, 123.5, true, {{"vibration_steps", 1000}}};
  return r;
}

}  // namespace

TEST_CASE("the per-period statistics skip the transient and take the sample deviation", "[result]") {
  const PeriodStats st = period_stats({100.0, 1.0, 2.0, 6.0}, 1);
  CHECK(st.periods == 3);
  CHECK(st.mean_m_s == 3.0);
  CHECK(st.min_m_s == 1.0);
  CHECK(st.max_m_s == 6.0);
  CHECK(st.stddev_m_s == Approx(std::sqrt((4.0 + 1.0 + 9.0) / 2.0)).epsilon(1e-15));
  CHECK(period_stats({5.0}, 0).stddev_m_s == 0.0);  // one period: no spread to estimate
  CHECK(period_stats({5.0, 6.0}, 3).periods == 0);  // the transient takes every period
}

TEST_CASE("a measured result takes its state from the mean, none with too few periods", "[result]") {
  DemResult r;
  r.measure({-9e-3, 1e-3, 2e-3}, 1);
  CHECK(r.measured_periods == 2);
  CHECK(r.transient_periods_skipped == 1);
  CHECK(r.conveying_velocity_mm_s == Approx(1.5));
  CHECK(r.period_conveying_velocity_mm_s.size() == 3);
  REQUIRE(r.flow_state);
  CHECK(*r.flow_state == FlowState::Conveyed);
  r.measure({-9e-3, 1e-3}, 1);
  CHECK_FALSE(r.flow_state);  // one measured period is one stroke, not a drift
  CHECK(to_json(r)["flow_state"].is_null());
  CHECK(to_json(r)["flow_state_description"].get<std::string>().find("undetermined") == 0);
}

TEST_CASE("a result read back is the result written, for both engines", "[result]") {
  for (const bool liggghts : {false, true}) {
    const DemResult r = full_result(liggghts);
    const fs::path dir = fresh_dir(liggghts ? "liggghts" : "embedded");
    write_dem_result(dir, r);
    const DemResult back = read_dem_result(dir);
    CHECK(to_json(back) == to_json(r));
    CHECK(back.engine == r.engine);
    CHECK(back.steps == r.steps);
    CHECK(back.conveying_velocity_mm_s == r.conveying_velocity_mm_s);  // the file's mm/s, bit for bit
    CHECK(back.repose_angle_deg == r.repose_angle_deg);
    CHECK(back.liggghts.has_value() == liggghts);
    if (liggghts) CHECK(back.liggghts->memory_per_rank_mb == 123.5);
  }
  // What only LIGGGHTS knows is not written for the embedded engine.
  const nlohmann::json embedded = to_json(full_result(false));
  CHECK_FALSE(embedded.contains("mpi_ranks"));
  CHECK(embedded["engine"] == "embedded");
}

TEST_CASE("a broken result is refused by file and key", "[result]") {
  const fs::path dir = fresh_dir("broken");
  nlohmann::json j = to_json(full_result(false));
  j.erase("measured_periods");
  write_file_atomically(dir / result_file, j.dump());
  CHECK_THROWS_WITH(read_dem_result(dir), Catch::Contains((dir / result_file).string()) &&
                                              Catch::Contains("\"measured_periods\""));
  j = to_json(full_result(false));
  j["steps"] = "many";
  CHECK_THROWS_WITH(dem_result_from_json(j, "run/result.json"),
                    Catch::Contains("run/result.json") && Catch::Contains("\"steps\" holds \"many\""));
  j = to_json(full_result(false));
  j["flow_state"] = 4;
  CHECK_THROWS_WITH(dem_result_from_json(j, "r"), Catch::Contains("flow_state 4"));
  j = to_json(full_result(true));
  j.erase("mpi_ranks");
  CHECK_THROWS_WITH(dem_result_from_json(j, "r"), Catch::Contains("\"mpi_ranks\""));
  write_file_atomically(dir / result_file, "{\"conveying");
  CHECK_THROWS_WITH(read_dem_result(dir), Catch::Contains("malformed JSON"));
}

TEST_CASE("a result from before the engine and Bond number keys reads as the embedded engine's", "[result]") {
  nlohmann::json j = to_json(full_result(false));
  for (const char* k : {"engine", "engine_version", "bond_number", "repose_angle_deg", "settle_wall_time_s"})
    j.erase(k);
  j["provenance"]["engine"] = "embedded";
  const DemResult r = dem_result_from_json(j, "old");
  CHECK(r.engine == "embedded");
  CHECK(r.engine_version == "0.1.0");  // the provenance's version
  CHECK(r.bond_number == 0.0);         // no cohesion then
  CHECK_FALSE(r.repose_angle_deg);
  CHECK_FALSE(r.settle_wall_time_s);
}
