// Campaigns: Latin hypercube strata, the run cache, resume after an interruption, failed runs
// recorded and skipped, settled beds shared, engines never sharing a cache entry, shards and
// their merge. The DEM is
// replaced by an injected runner that writes what the real one writes (checkpoint, settled
// state, result), so the cache logic is tested in milliseconds.
#include <catch2/catch.hpp>

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <atomic>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <vector>

#include "calibrate/campaign.hpp"
#include "calibrate/campaign_shard.hpp"
#include "calibrate_test_support.hpp"
#include "fake_dem_result.hpp"
#include "core/input_error.hpp"
#include "core/provenance.hpp"
#include "core/text_file.hpp"
#include "dem/system.hpp"

using namespace vibcon;
using namespace vibcon::calibrate;
using vibcon::test::fresh_dir;
using vibcon::test::write_campaign;
namespace fs = std::filesystem;

namespace {


const char* five_points = R"(
name = "tiny"
seed = 3
[dem]
duration_s = 0.1
[[group]]
name = "amp"
points = [{amplitude_mm = 0.2}, {amplitude_mm = 0.3}, {amplitude_mm = 0.4}]
[[group]]
name = "held"
role = "verify"
latin_hypercube = 2
ranges = {frequency_hz = [30.0, 50.0]}
)";

struct Interrupted {};  // not a std::exception: escapes the campaign like a kill would

// Writes what run_dem writes. Counts calls per output folder and remembers resume flags.
struct FakeDem {
  std::map<std::string, int> calls;
  std::set<std::string> resumed;
  int interrupt_at_call = -1;  // throws Interrupted at this call, after writing a checkpoint
  int total = 0;
  std::string blow_up_amplitude_mm;
  std::string settled_state;               // relative path a run that settles writes ("": none)
  bool settled_is_folder = false;
  std::vector<std::string> settled_paths;  // RunOptions::settled_path of each call

  dem::DemResult operator()(const Scenario& s, const dem::DemSettings&, const dem::RunOptions& o) {
    ++total;
    calls[o.output_dir]++;
    if (o.resume) resumed.insert(o.output_dir);
    settled_paths.push_back(o.settled_path);
    fs::create_directories(o.output_dir);
    if (!settled_state.empty() && o.settled_path.empty()) {
      const fs::path st = fs::path(o.output_dir) / settled_state;
      if (settled_is_folder) {
        fs::create_directories(st);
        write_file_atomically(st / "heap.restart", "heap");
        write_file_atomically(st / "heap.json", "{}");
      } else {
        fs::create_directories(st.parent_path());
        write_file_atomically(st, "heap");
      }
    }
    write_file_atomically(fs::path(o.output_dir) / dem::checkpoint_file, "state");
    if (total == interrupt_at_call) throw Interrupted{};
    const double a_mm = s.drive.amplitude_m() * 1e3;
    if (!blow_up_amplitude_mm.empty() && std::abs(a_mm - std::stod(blow_up_amplitude_mm)) < 1e-9)
      throw dem::BlowUp("particle 7 overlaps by 0.5 radius");
    const dem::DemResult r = testing::fake_dem_result(10.0 * a_mm);
    dem::write_dem_result(o.output_dir, r);
    return r;
  }
};

DemEngine engine_of(FakeDem& f) {
  return embedded_engine([&f](const Scenario& s, const dem::DemSettings& d, const dem::RunOptions& o) { return f(s, d, o); });
}

}  // namespace

TEST_CASE("Latin hypercube: one sample per stratum in every variable, reproducible by seed", "[calibrate][campaign]") {
  const auto a = latin_hypercube(8, {{0.0, 1.0}, {10.0, 20.0}}, 42);
  const auto b = latin_hypercube(8, {{0.0, 1.0}, {10.0, 20.0}}, 42);
  CHECK(a == b);
  CHECK(a != latin_hypercube(8, {{0.0, 1.0}, {10.0, 20.0}}, 43));
  for (int k = 0; k < 2; ++k) {
    std::set<int> strata;
    for (const auto& s : a) strata.insert(static_cast<int>((s[k] - (k ? 10.0 : 0.0)) / (k ? 10.0 : 1.0) * 8));
    CHECK(strata.size() == 8);
  }
}

TEST_CASE("campaign design expands groups and refuses an empty design", "[calibrate][campaign]") {
  const fs::path dir = fresh_dir("design");
  const CampaignDesign d = read_campaign(write_campaign(dir, five_points).string());
  REQUIRE(d.points.size() == 5);
  CHECK(d.points[0].id == "amp-01");
  CHECK(d.points[3].role == Role::Verify);
  CHECK(d.run.duration_s == 0.1);
  CHECK_THROWS_WITH(read_campaign(write_campaign(dir, "name = \"x\"\n").string()), Catch::Contains("empty"));
  CHECK_THROWS_AS(read_campaign(write_campaign(dir, "[[group]]\nname = \"g\"\npoints = [{amplitude = 1.0}]\n").string()),
                  InputError);
}

TEST_CASE("an interrupted campaign redoes none of its finished runs and resumes the one in progress",
          "[calibrate][campaign]") {
  const fs::path dir = fresh_dir("resume");
  const CampaignDesign d = read_campaign(write_campaign(dir, five_points).string());
  CampaignSettings cs;
  cs.cache_dir = (dir / "cache").string();

  FakeDem first;
  first.interrupt_at_call = 3;  // two runs finish, the third is killed after a checkpoint
  CHECK_THROWS_AS(run_campaign(d, cs, engine_of(first)), Interrupted);
  CHECK(first.total == 3);

  FakeDem second;
  const CampaignOutcome out = run_campaign(d, cs, engine_of(second));
  CHECK(second.total == 3);  // the interrupted one and the two never started
  for (int i = 0; i < 2; ++i)
    CHECK(second.calls.count((fs::path(cs.cache_dir) / cache_key(d, d.points[i], embedded_engine())).string()) == 0);
  const std::string third = (fs::path(cs.cache_dir) / cache_key(d, d.points[2], embedded_engine())).string();
  CHECK(second.resumed == std::set<std::string>{third});
  REQUIRE(out.dataset.points.size() == 5);
  CHECK(out.runs[0].status == RunStatus::Cached);
  CHECK(out.runs[2].status == RunStatus::Resumed);
  CHECK(out.dataset.points[1].velocity_m_s.value() == Approx(3e-3));

  FakeDem third_pass;
  run_campaign(d, cs, engine_of(third_pass));
  CHECK(third_pass.total == 0);
}

TEST_CASE("a run that blows up is recorded as failed, the campaign goes on, and it is not retried",
          "[calibrate][campaign]") {
  const fs::path dir = fresh_dir("failed");
  const CampaignDesign d = read_campaign(write_campaign(dir, five_points).string());
  CampaignSettings cs;
  cs.cache_dir = (dir / "cache").string();
  FakeDem f;
  f.blow_up_amplitude_mm = "0.3";
  const CampaignOutcome out = run_campaign(d, cs, engine_of(f));
  CHECK(f.total == 5);
  REQUIRE(out.dataset.failed.size() == 1);
  CHECK(out.dataset.failed[0].id == "amp-02");
  CHECK_THAT(out.dataset.failed[0].message, Catch::Contains("overlaps"));
  CHECK(out.dataset.points.size() == 4);

  FakeDem again;
  const CampaignOutcome out2 = run_campaign(d, cs, engine_of(again));
  CHECK(again.total == 0);
  CHECK(out2.runs[1].status == RunStatus::PreviouslyFailed);
  cs.retry_failed = true;
  run_campaign(d, cs, engine_of(again));
  CHECK(again.total == 1);
}

TEST_CASE("the cache key changes with the scenario and the DEM settings, not with threads", "[calibrate][campaign]") {
  const fs::path dir = fresh_dir("key");
  CampaignDesign d = read_campaign(write_campaign(dir, five_points).string());
  const DemEngine e = embedded_engine();
  const std::string k = cache_key(d, d.points[0], e);
  CHECK(k != cache_key(d, d.points[1], e));
  d.run.threads = 2;
  CHECK(k == cache_key(d, d.points[0], e));
  d.settings.rayleigh_fraction = 0.2;
  CHECK(k != cache_key(d, d.points[0], e));
}

TEST_CASE("two engines, or two LIGGGHTS versions, never share a cache entry", "[calibrate][campaign]") {
  const fs::path dir = fresh_dir("engines");
  const CampaignDesign d = read_campaign(write_campaign(dir, five_points).string());
  DemEngine other = embedded_engine();
  other.name = liggghts_engine_name;
  other.version = "LIGGGHTS-PUBLIC 3.8.0";
  const std::string embedded = cache_key(d, d.points[0], embedded_engine());
  const std::string liggghts = cache_key(d, d.points[0], other);
  CHECK(embedded != liggghts);
  other.version = "LIGGGHTS-PUBLIC 3.9.0";
  CHECK(cache_key(d, d.points[0], other) != liggghts);
}

TEST_CASE("runs that differ only in the drive start from the first one's settled bed, file or folder",
          "[calibrate][campaign]") {
  for (const bool folder : {false, true}) {
    INFO((folder ? "settled state is a folder" : "settled state is a file"));
    const fs::path dir = fresh_dir(folder ? "settled-folder" : "settled-file");
    const CampaignDesign d = read_campaign(write_campaign(dir, five_points).string());
    CampaignSettings cs;
    cs.cache_dir = (dir / "cache").string();
    FakeDem f;
    f.settled_state = folder ? "liggghts/settled" : "settled.bin";
    f.settled_is_folder = folder;
    DemEngine e = engine_of(f);
    e.settled_state = f.settled_state;
    run_campaign(d, cs, e);
    // The amplitude group differs only in A: the first settles, the two others start from it.
    REQUIRE(f.settled_paths.size() == 5);
    CHECK(f.settled_paths[0].empty());
    const fs::path shared = fs::path(cs.cache_dir) / "settled" / e.settled_name(d.points[0].scenario, d.settings, d.run.seed);
    CHECK(f.settled_paths[1] == shared.string());
    CHECK(f.settled_paths[2] == shared.string());
    CHECK(fs::exists(folder ? shared / "heap.json" : shared));
    CHECK_FALSE(fs::exists(shared.string() + ".partial"));
  }
}

TEST_CASE("a campaign with LIGGGHTS refuses a point it cannot run before writing anything", "[calibrate][campaign]") {
  const fs::path dir = fresh_dir("liggghts-periodic");
  const CampaignDesign d = read_campaign(
      write_campaign(dir, "name = \"p\"\n[dem]\nperiodic = true\n[defaults]\nbed_depth_mm = 0.6\n"
                          "[[group]]\nname = \"a\"\npoints = [{amplitude_mm = 0.4}]\n").string());
  CampaignSettings cs;
  cs.cache_dir = (dir / "cache").string();
  FakeDem f;
  DemEngine e = engine_of(f);
  e.name = liggghts_engine_name;
  CHECK_THROWS_WITH(run_campaign(d, cs, e), Catch::Contains("point a-01, --engine liggghts: [dem] periodic = true"));
  CHECK(f.total == 0);
  CHECK_FALSE(fs::exists(cs.cache_dir));
}

TEST_CASE("a point another process is running is skipped, not computed twice", "[calibrate][campaign]") {
  const fs::path dir = fresh_dir("locked");
  const CampaignDesign d = read_campaign(write_campaign(dir, five_points).string());
  CampaignSettings cs;
  cs.cache_dir = (dir / "cache").string();
  FakeDem f;
  const DemEngine e = engine_of(f);
  // Another campaign holds the second point: its lock, taken as that process would.
  const fs::path busy = fs::path(cs.cache_dir) / cache_key(d, d.points[1], e);
  fs::create_directories(busy);
  const int fd = ::open((busy / "run.lock").c_str(), O_CREAT | O_RDWR, 0644);
  REQUIRE(fd >= 0);
  REQUIRE(::flock(fd, LOCK_EX | LOCK_NB) == 0);
  const CampaignOutcome first = run_campaign(d, cs, e);
  CHECK(f.calls.count(busy.string()) == 0);
  CHECK(first.runs[1].status == RunStatus::NotRun);
  CHECK_THAT(first.runs[1].message, Catch::Contains("another process"));
  CHECK(first.dataset.points.size() == d.points.size() - 1);
  // Once the other process lets go (ends or dies), the point runs.
  ::close(fd);
  const CampaignOutcome second = run_campaign(d, cs, e);
  CHECK(f.calls[busy.string()] == 1);
  CHECK(second.dataset.points.size() == d.points.size());
}

TEST_CASE("shard I of N takes every N-th point from I; bad shards are refused naming the field",
          "[calibrate][campaign]") {
  const fs::path dir = fresh_dir("shard-select");
  const CampaignDesign d = read_campaign(write_campaign(dir, five_points).string());
  auto ids = [](const CampaignDesign& part) {
    std::vector<std::string> v;
    for (const auto& p : part.points) v.push_back(p.id);
    return v;
  };
  CHECK(ids(shard_of(d, parse_campaign_shard("1/2", 5))) == std::vector<std::string>{"amp-01", "amp-03", "held-02"});
  CHECK(ids(shard_of(d, parse_campaign_shard("2/2", 5))) == std::vector<std::string>{"amp-02", "held-01"});
  CHECK(ids(shard_of(d, parse_campaign_shard("1/1", 5))) == ids(d));
  CHECK(ids(shard_of(d, parse_campaign_shard("5/5", 5))) == std::vector<std::string>{"held-02"});
  for (const char* bad : {"0/2", "3/2", "1/6", "1/0", "2", "/2", "1/", "a/2", "1/2/3", "+1/2", " 1/2", "1/2 "})
    CHECK_THROWS_WITH(parse_campaign_shard(bad, 5),
                      Catch::StartsWith("shard: \"" + std::string(bad) + "\" must be I/N with N in [1, 5]"));
}

TEST_CASE("shards on one cache, then a merge that runs nothing, give the one-process campaign's dataset",
          "[calibrate][campaign]") {
  const fs::path dir = fresh_dir("shards");
  const CampaignDesign d = read_campaign(write_campaign(dir, five_points).string());
  CampaignSettings whole;
  whole.cache_dir = (dir / "one").string();
  FakeDem one;
  const CampaignOutcome reference = run_campaign(d, whole, engine_of(one));

  CampaignSettings shared;
  shared.cache_dir = (dir / "shared").string();
  FakeDem f;
  run_campaign(shard_of(d, {1, 3}), shared, engine_of(f));
  CHECK(f.total == 2);
  CampaignSettings merge = shared;
  merge.cached_only = true;
  const auto missing = unfinished_runs(run_campaign(d, merge, engine_of(f)));
  REQUIRE(missing.size() == 3);
  CHECK(missing[0].id == "amp-02");
  CHECK(missing[2].id == "held-02");
  run_campaign(shard_of(d, {2, 3}), shared, engine_of(f));
  run_campaign(shard_of(d, {3, 3}), shared, engine_of(f));
  CHECK(f.total == 5);  // each point once
  const CampaignOutcome merged = run_campaign(d, merge, engine_of(f));
  CHECK(f.total == 5);  // the merge ran nothing
  CHECK(unfinished_runs(merged).empty());
  nlohmann::json a = dataset_to_json(reference.dataset), b = dataset_to_json(merged.dataset);
  a["provenance"] = without_making_stamp(a["provenance"]);
  b["provenance"] = without_making_stamp(b["provenance"]);
  CHECK(a == b);
}
