// Run cache keys and run manifests: what enters a key and what does not, a manifest written
// from a campaign and read back, a cache held against it (a changed byte of a time series, a
// missing run), a changed campaign refused; and the shipped manifests against the shipped
// campaigns and datasets, which replaces keeping the raw runs in the tree.
#include <catch2/catch.hpp>

#include <algorithm>
#include <filesystem>
#include <fstream>

#include "calibrate/campaign.hpp"
#include "calibrate_test_support.hpp"
#include "calibrate/run_key.hpp"
#include "calibrate/run_manifest.hpp"
#include "fake_dem_result.hpp"
#include "core/input_error.hpp"
#include "core/scenario_io.hpp"
#include "core/text_file.hpp"
#include "core/units.hpp"
#include "dem/physics_version.hpp"

using namespace vibcon;
using namespace vibcon::calibrate;
using vibcon::test::fresh_dir;
using vibcon::test::write_campaign;
namespace fs = std::filesystem;

namespace {

const char* three_points = R"(
name = "tiny"
seed = 3
[dem]
duration_s = 0.1
[[group]]
name = "amp"
points = [{amplitude_mm = 0.2}, {amplitude_mm = 0.3}, {amplitude_mm = 0.4}]
)";

// Writes a result and a time series as the real DEM does, both decided by the amplitude.
DemEngine fake_engine() {
  return embedded_engine([](const Scenario& s, const dem::DemSettings&, const dem::RunOptions& o) {
    fs::create_directories(o.output_dir);
    const double a_mm = s.drive.amplitude_m() * 1e3;
    const dem::DemResult r = testing::fake_dem_result(10.0 * a_mm);
    write_file_atomically(fs::path(o.output_dir) / dem::timeseries_file,
                          "t_s,v_p_m_s\n0," + std::to_string(a_mm) + "\n");
    dem::write_dem_result(o.output_dir, r);
    return r;
  });
}

}  // namespace

TEST_CASE("a run key holds what decides the result and nothing else", "[calibrate][manifest]") {
  const Scenario s = paper_scenario();
  const dem::DemSettings d;
  const dem::RunOptions o;
  const DemEngine e = embedded_engine();
  const std::string k = run_key(s, d, o, e);
  CHECK(k.size() == 16);

  // Threads, output folder, resume flag, quietness and the scenario's name change nothing.
  dem::RunOptions o2 = o;
  o2.threads = 1;
  o2.output_dir = "/elsewhere";
  o2.quiet = true;
  o2.checkpoint_interval_s = 0.01;
  Scenario s2 = s;
  s2.name = "another-label";
  CHECK(run_key(s2, d, o2, e) == k);

  // What the physics sees does.
  Scenario s3 = s;
  s3.drive = drive_at(s, 0.3e-3, 40.0);
  CHECK(run_key(s3, d, o, e) != k);
  dem::DemSettings d2 = d;
  d2.rayleigh_fraction = 0.2;
  CHECK(run_key(s, d2, o, e) != k);
  dem::RunOptions o3 = o;
  o3.seed = 2;
  CHECK(run_key(s, d, o3, e) != k);
  o3 = o;
  o3.duration_s = 2.0;
  CHECK(run_key(s, d, o3, e) != k);
  DemEngine e2 = e;
  e2.version = "embedded-dem-2";
  CHECK(run_key(s, d, o, e2) != k);
  CHECK(run_key_json(s, d, o, e).at("engine_version") == dem::physics_version);
}

TEST_CASE("a run key names only what differs from the frozen reference", "[calibrate][manifest]") {
  // The reference is the code's defaults at physics version 1; today's defaults still equal
  // it, so a default run's key holds no scenario or settings field. A changed default shows
  // up here, and in every key that uses it.
  const nlohmann::json j = run_key_json(Scenario{}, dem::DemSettings{}, dem::RunOptions{}, embedded_engine());
  CHECK(j.at("scenario") == nlohmann::json::object());
  CHECK(j.at("dem_settings") == nlohmann::json::object());
  dem::DemSettings periodic;
  periodic.periodic = true;
  CHECK(run_key_json(Scenario{}, periodic, dem::RunOptions{}, embedded_engine()).at("dem_settings") ==
        nlohmann::json{{"periodic", true}});
}

TEST_CASE("a manifest is written from a campaign, read back, and holds a cache to account", "[calibrate][manifest]") {
  const fs::path dir = fresh_dir("roundtrip");
  const CampaignDesign d = read_campaign(write_campaign(dir, three_points).string());
  const DemEngine e = fake_engine();
  CampaignSettings cs;
  cs.cache_dir = (dir / "cache").string();
  const CampaignOutcome out = run_campaign(d, cs, e);
  const RunManifest m = make_run_manifest(d, out, e, cs.cache_dir, "tiny-dem.json");
  REQUIRE(m.runs.size() == 3);
  CHECK(m.runs[1].status == "measured");
  CHECK(m.runs[1].v_c_mm_s == Approx(3.0));
  CHECK(m.runs[1].key == cache_key(d, d.points[1], e));

  const fs::path path = dir / "manifest.json";
  write_file_atomically(path, manifest_to_json(m).dump(2));
  const RunManifest back = read_run_manifest(path.string());
  CHECK(manifest_to_json(back) == manifest_to_json(m));
  CHECK(manifest_file_holds(path.string(), m));
  RunManifest other = m;
  other.runs[0].v_c_mm_s += 1e-12;
  CHECK_FALSE(manifest_file_holds(path.string(), other));
  other = m;
  other.runs[0].wall_time_s = 99.0;  // the machine's speed, not the physics
  other.provenance["created_utc"] = "later";
  CHECK(manifest_file_holds(path.string(), other));

  for (const CacheCheck& c : check_cache(back, cs.cache_dir)) CHECK(c.match == CacheMatch::Matches);
  check_campaign_matches_manifest(d, e, back, path.string());

  // One byte of one time series changed, one run gone: both named.
  const fs::path series = fs::path(cs.cache_dir) / m.runs[0].key / dem::timeseries_file;
  std::string text = read_text_file(series.string());
  text[text.size() - 2] = text[text.size() - 2] == '0' ? '1' : '0';
  write_file_atomically(series, text);
  fs::remove_all(fs::path(cs.cache_dir) / m.runs[2].key);
  const auto checks = check_cache(back, cs.cache_dir);
  CHECK(checks[0].match == CacheMatch::Differs);
  CHECK_THAT(checks[0].detail, Catch::Contains("timeseries fnv1a64"));
  CHECK(checks[1].match == CacheMatch::Matches);
  CHECK(checks[2].match == CacheMatch::Missing);

  // The campaign file edited after the manifest was written: refused, naming the run.
  const CampaignDesign changed = read_campaign(
      write_campaign(dir, std::string(three_points) + "[defaults]\nincline_deg = 4.0\n").string());
  CHECK_THROWS_WITH(check_campaign_matches_manifest(changed, e, back, path.string()),
                    Catch::Contains("runs[0]") && Catch::Contains("changed"));
}

TEST_CASE("a malformed manifest is refused, naming the file and the field", "[calibrate][manifest]") {
  const fs::path dir = fresh_dir("malformed");
  const fs::path p = dir / "m.json";
  auto refused_with = [&](const std::string& body, const std::string& what) {
    write_file_atomically(p, body);
    CHECK_THROWS_WITH(read_run_manifest(p.string()), Catch::Contains(what));
  };
  const nlohmann::json good = {{"format", manifest_format}, {"version", manifest_format_version},
                               {"campaign", "c.toml"}, {"dataset", "d.json"}, {"engine", "embedded"},
                               {"engine_version", "embedded-dem-1"}, {"provenance", nlohmann::json::object()},
                               {"runs", nlohmann::json::array()}};
  write_file_atomically(p, good.dump());
  CHECK(read_run_manifest(p.string()).runs.empty());
  refused_with("{", "not JSON");
  nlohmann::json j = good;
  j["version"] = 7;
  refused_with(j.dump(), "version");
  j = good;
  j.erase("campaign");
  refused_with(j.dump(), "campaign: missing");
  j = good;
  j["runs"] = {{{"id", "a"}, {"key", "k"}, {"overrides", {}}, {"key_inputs", {}}, {"status", "done"}}};
  refused_with(j.dump(), "runs[0] status");
  j["runs"][0]["status"] = "measured";
  refused_with(j.dump(), "runs[0] v_c_mm_s: missing");
}

TEST_CASE("every shipped DEM dataset has a manifest that its campaign and its points agree with",
          "[calibrate][manifest]") {
  // The raw runs live in a cache outside the tree; the manifests are what stays. A campaign
  // file, a key reference or a physics version that changed, or a dataset remade from other
  // runs, fails here.
  size_t manifests = 0;
  for (const auto& entry : fs::directory_iterator("data/datasets")) {
    const std::string name = entry.path().filename().string();
    const std::string suffix = "-dem.json";
    if (name.size() <= suffix.size() || name.compare(name.size() - suffix.size(), suffix.size(), suffix) != 0) continue;
    const std::string campaign = name.substr(0, name.size() - suffix.size());
    INFO(name);
    const fs::path mpath = fs::path("data/manifests") / (campaign + ".json");
    REQUIRE(fs::exists(mpath));
    const RunManifest m = read_run_manifest(mpath.string());
    CHECK(m.dataset == entry.path().string());
    const CampaignDesign d = read_campaign(m.campaign);
    check_campaign_matches_manifest(d, embedded_engine(), m, mpath.string());
    const Dataset ds = read_dataset(entry.path().string());
    size_t measured = 0;
    for (const ManifestRun& r : m.runs) {
      if (r.status != "measured") continue;
      ++measured;
      INFO(r.id);
      const auto it = std::find_if(ds.points.begin(), ds.points.end(), [&](const DataPoint& p) { return p.id == r.id; });
      REQUIRE(it != ds.points.end());
      CHECK(it->velocity_m_s == Approx(units::mm_to_m(r.v_c_mm_s)).epsilon(1e-12));
      CHECK(it->velocity_spread_m_s == Approx(units::mm_to_m(r.v_c_stddev_mm_s)).epsilon(1e-12));
      CHECK(it->periods == r.measured_periods);
      CHECK(static_cast<int>(it->allowed_states.at(0)) == r.flow_state);
      CHECK(r.timeseries_fnv1a64.size() == 16);
    }
    CHECK(measured == ds.points.size());
    ++manifests;
  }
  CHECK(manifests >= 14);
}
