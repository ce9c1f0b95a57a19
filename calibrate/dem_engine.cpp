// The embedded and the LIGGGHTS engine as campaign engines.
#include "calibrate/dem_engine.hpp"

#include "core/input_error.hpp"
#include "core/provenance.hpp"
#include "core/text_hash.hpp"
#include "dem/liggghts/case.hpp"
#include "dem/physics_version.hpp"
#include "dem/liggghts/folder_run.hpp"
#include "dem/liggghts/runner.hpp"

namespace vibcon::calibrate {

namespace lg = dem::liggghts;

void check_engine_name(const std::string& name) {
  if (name != embedded_engine_name && name != liggghts_engine_name)
    throw_bad_field("engine", name, "must be embedded or liggghts");
}

DemEngine embedded_engine(DemRunner runner) {
  DemEngine e;
  e.name = embedded_engine_name;
  e.version = dem::physics_version;
  e.run = runner ? std::move(runner)
                 : [](const Scenario& s, const dem::DemSettings& d, const dem::RunOptions& o) { return dem::run_dem(s, d, o); };
  e.settled_state = dem::settled_file;
  e.settled_name = [](const Scenario& s, const dem::DemSettings& d, std::uint64_t seed) {
    return dem::preparation_hash(s, d, seed) + ".bin";
  };
  return e;
}

DemEngine liggghts_engine(int ranks) {
  if (ranks < 1 || ranks > 4096) throw_bad_field("mpi_ranks", ranks, "must be in [1, 4096]");
  DemEngine e;
  e.name = liggghts_engine_name;
  const lg::Toolchain tools = lg::find_toolchain();
  e.version = lg::liggghts_version(tools);
  e.run_settings = {{"mpi_ranks", ranks}};
  e.run = [ranks, tools](const Scenario& s, const dem::DemSettings& d, const dem::RunOptions& o) {
    return lg::run_in_folder(s, d, o, ranks, tools);
  };
  e.settled_state = std::string(lg::folder_case) + "/" + lg::settled_folder;
  // A restart file is LIGGGHTS' own binary format: a heap is shared only within one version.
  e.settled_name = [version = e.version](const Scenario& s, const dem::DemSettings& d, std::uint64_t seed) {
    return text_hash_hex(lg::liggghts_preparation_hash(s, d, seed) + " " + version) + "-liggghts";
  };
  return e;
}

void check_point_for_engine(const std::string& engine, const std::string& point_id, const Scenario& s,
                            const dem::DemSettings& d, const dem::RunOptions& o) {
  check_engine_name(engine);
  if (engine != liggghts_engine_name) return;  // the design reader validated it for the embedded DEM
  try {
    dem::RunOptions per_run = o;
    per_run.output_dir = "(per run)";
    lg::plan_case(s, d, per_run);
  } catch (const InputError& e) {
    throw InputError("point " + point_id + ", --engine liggghts: " + e.what());
  }
}

}  // namespace vibcon::calibrate
