// Whole runs on a small heap: pouring settles and gives a heap with an angle of repose;
// the run is deterministic (same seed: identical; 1 and 2 threads: identical); a checkpoint
// resumed continues bit for bit; bad input writes nothing.
#include <catch2/catch.hpp>

#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <vector>

#include "core/input_error.hpp"
#include "dem/checkpoint.hpp"
#include "dem/preparation.hpp"
#include "core/folder_lock.hpp"
#include "dem/run.hpp"
#include "dem/system.hpp"
#include "dem/time_step.hpp"
#include "dem_test_support.hpp"

using namespace vibcon;
using namespace vibcon::dem;
namespace fs = std::filesystem;

namespace {

// 150 spheres of a softer sand (G / 10: a 3x longer step) poured on the paper's fins.
Scenario small_scenario() {
  Scenario s = paper_scenario();
  s.material.particle_shear_modulus_pa = 5e6;
  s.bed.particle_count = 150;
  s.trough.length_m = 10e-3;
  s.trough.width_m = 2e-3;
  return s;
}

DemSettings small_settings() {
  DemSettings d;
  d.hopper_radius_m = 0.4e-3;
  d.settle_ke_ratio = 1e-4;
  d.settle_hold_time_s = 1e-3;
  d.settle_max_time_s = 0.5;
  d.transient_periods = 0;
  return d;
}

// The folders of this test process, removed when it exits.
struct ScratchFolders {
  std::vector<fs::path> made;
  ~ScratchFolders() {
    std::error_code ignored;
    for (const auto& d : made) fs::remove_all(d, ignored);
  }
};
ScratchFolders scratch;

// One folder per test process: ctest runs test cases in parallel processes, and several of
// them make the shared reference run.
fs::path fresh_dir(const std::string& name) {
  const fs::path dir =
      fs::temp_directory_path() / ("vibcon_dem_test_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  scratch.made.push_back(dir);
  return dir;
}

std::string file_text(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

RunOptions options(const fs::path& dir, double duration_s, int threads) {
  RunOptions o;
  o.output_dir = dir.string();
  o.duration_s = duration_s;
  o.output_interval_s = 2e-4;
  o.checkpoint_interval_s = 2e-3;
  o.threads = threads;
  o.seed = 5;
  o.quiet = true;
  return o;
}

// Wall time of the reference run's whole run_dem call [s].
double reference_run_wall_s = 0.0;

// One poured, settled and briefly vibrated heap on one thread, shared by the tests below.
const fs::path& reference_run() {
  static const fs::path dir = [] {
    const fs::path d = fresh_dir("reference");
    const auto t0 = std::chrono::steady_clock::now();
    run_dem(small_scenario(), small_settings(), options(d, 6e-3, 1));
    reference_run_wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    return d;
  }();
  return dir;
}

}  // namespace

TEST_CASE("a poured heap settles and has an angle of repose") {
  const auto r = nlohmann::json::parse(file_text(reference_run() / result_file));
  CHECK(r["settle_kinetic_energy_ratio"].get<double>() < small_settings().settle_ke_ratio);
  const double angle = r["repose_angle_deg"].get<double>();
  INFO("angle of repose " << angle << " deg after " << r["settle_time_s"].get<double>() << " s");
  // A frictional heap (mu_s 0.6, mu_r 0.075) stands well above a flat spill and below a wall.
  CHECK(angle > 12.0);
  CHECK(angle < 40.0);
}

TEST_CASE("DEM runs are deterministic across thread counts and resume bit for bit") {
  const Scenario s = small_scenario();
  const DemSettings d = small_settings();
  const fs::path a = reference_run(), b = fresh_dir("b"), c = fresh_dir("c");
  const std::string settled = (a / settled_file).string();
  RunOptions ob = options(b, 6e-3, 2);
  ob.settled_path = settled;
  run_dem(s, d, ob);
  // Interrupted at 2 ms (the first checkpoint) and resumed to 6 ms.
  RunOptions oc = options(c, 2e-3, 2);
  oc.settled_path = settled;
  run_dem(s, d, oc);
  RunOptions resume = options(c, 6e-3, 2);
  resume.resume = true;
  run_dem(s, d, resume);

  const std::string series = file_text(a / timeseries_file);
  CHECK(series.size() > 1000);
  // Settled in process on one thread == loaded from the file on two threads == resumed.
  CHECK(series == file_text(b / timeseries_file));
  CHECK(series == file_text(c / timeseries_file));
  // A checkpoint refuses a run that is not its own.
  DemSystem probe(s, d, checked_time_step(s, d, 1e-3));
  CHECK_THROWS_AS(load_checkpoint((a / checkpoint_file).string(), probe, "vibrating", "wrong"), InputError);
  CHECK_THROWS_AS(load_checkpoint(settled, probe, "vibrating", preparation_hash(s, d, 5)), InputError);
}

TEST_CASE("a different seed gives a different heap") {
  const Scenario s = small_scenario();
  const DemSettings d = small_settings();
  DemSystem one(s, d, 1e-6), two(s, d, 1e-6);
  generate_hopper(one, 1);
  generate_hopper(two, 2);
  CHECK(one.particles().x != two.particles().x);
}

TEST_CASE("bad DEM input is refused before anything is written") {
  const Scenario s = small_scenario();
  const fs::path dir = fresh_dir("bad");
  {
    DemSettings d = small_settings();
    d.hopper_max_height_m = 0.3e-3;  // one layer: 150 spheres do not fit
    CHECK_THROWS_AS(run_dem(s, d, options(dir, 1e-3, 1)), InputError);
  }
  {
    DemSettings d = small_settings();
    d.time_step_s = 1e-5;  // far above the Hertz contact time / 10
    CHECK_THROWS_AS(run_dem(s, d, options(dir, 1e-3, 1)), InputError);
  }
  {
    DemSettings d = small_settings();
    d.drive_ramp_periods = -1.0;
    CHECK_THROWS_AS(run_dem(s, d, options(dir, 1e-3, 1)), InputError);
  }
  {
    RunOptions o = options(dir, -1.0, 1);
    CHECK_THROWS_AS(run_dem(s, small_settings(), o), InputError);
    o = options(dir, 1e-3, 1);
    o.resume = true;  // nothing to resume
    CHECK_THROWS_AS(run_dem(s, small_settings(), o), InputError);
  }
  CHECK_FALSE(fs::exists(dir));
}

TEST_CASE("a run into a folder another process runs in is refused, and one whose caller holds the lock runs") {
  const fs::path dir = fresh_dir("locked");
  const FolderLock other(dir);  // a second open of the lock file conflicts even in one process
  REQUIRE(other.held());
  CHECK_THROWS_WITH(run_dem(small_scenario(), small_settings(), options(dir, 2e-4, 1)),
                    Catch::Contains("another vibcon process is running in it"));
  CHECK_FALSE(fs::exists(dir / checkpoint_file));
  CHECK_FALSE(fs::exists(dir / settled_file));
  RunOptions held = options(dir, 2e-4, 1);
  held.folder_locked = true;  // as a campaign, which holds its run's lock
  held.settled_path = (reference_run() / settled_file).string();
  run_dem(small_scenario(), small_settings(), held);
  CHECK(fs::exists(dir / result_file));
}

TEST_CASE("a periodic-cell run reports the bed's own particle count") {
  Scenario s = small_scenario();
  s.bed.depth_m = 0.5e-3;
  DemSettings d = small_settings();
  d.periodic = true;
  d.periodic_pitches = 1;
  d.periodic_width_m = 0.4e-3;
  DemSystem probe(s, d, 1e-7);
  const long expected = periodic_bed_particle_count(probe);
  REQUIRE(expected != s.bed.particle_count);
  const fs::path dir = fresh_dir("periodic_count");
  const DemResult typed = run_dem(s, d, options(dir, 2e-4, 1));
  const auto r = nlohmann::json::parse(file_text(dir / result_file));
  CHECK(r == to_json(typed));  // the file holds what the run returned
  CHECK(r["engine"] == "embedded");
  CHECK(r["particles_initial"].get<long>() == expected);
  CHECK(r["particles_final"].get<long>() == expected);
  // 0.2 ms at 40 Hz measures no period: the state is undetermined, not "stationary".
  REQUIRE(r["measured_periods"].get<int>() == 0);
  CHECK(r["flow_state"].is_null());
  CHECK(r["flow_state_description"].get<std::string>().find("undetermined") == 0);
}

TEST_CASE("the vibration's wall time leaves out the settling, which is reported apart") {
  const auto r = nlohmann::json::parse(file_text(reference_run() / result_file));
  const double settle = r["settle_wall_time_s"].get<double>(), vibrate = r["wall_time_s"].get<double>();
  INFO("settling " << settle << " s, vibration " << vibrate << " s, whole call " << reference_run_wall_s << " s");
  CHECK(settle > 0.0);
  CHECK(vibrate > 0.0);
  // Counted twice, the settling would push the sum past the whole call's time.
  CHECK(settle + vibrate <= reference_run_wall_s);
  CHECK(r["particle_steps_per_s"].get<double>() ==
        Approx(r["steps"].get<double>() * r["particles_final"].get<double>() / vibrate));
}
