// `vibcon dem --engine liggghts`: case folder, mpirun and reader, behind the same result type.
#include "cli/dem_liggghts.hpp"

#include <cstdio>

#include "core/input_error.hpp"
#include "dem/liggghts/case.hpp"
#include "dem/liggghts/reader.hpp"
#include "dem/liggghts/runner.hpp"

namespace vibcon::cli {

void add_engine_options(CLI::App& cmd, EngineOptions& e) {
  auto* g = "Engine";
  cmd.add_option("--engine", e.engine, "embedded (this program) or liggghts (writes a LIGGGHTS case folder)")->capture_default_str()->group(g);
  cmd.add_flag("--run", e.run, "liggghts: run the case with mpirun and read its results back")->group(g);
  cmd.add_option("--np", e.ranks, "liggghts: MPI ranks for --run, >= 1")->capture_default_str()->group(g);
  cmd.add_flag("--collect", e.collect, "liggghts: read back the case in --output-dir that ran elsewhere")->group(g);
}

void validate(const EngineOptions& e) {
  if (e.engine != "embedded" && e.engine != "liggghts") throw_bad_field("--engine", e.engine, "must be embedded or liggghts");
  if (e.engine == "embedded" && (e.run || e.collect))
    throw InputError("--run and --collect belong to --engine liggghts (the embedded engine always runs)");
  if (e.run && e.collect) throw InputError("--run and --collect exclude each other");
  if (e.ranks < 1 || e.ranks > 4096) throw_bad_field("--np", e.ranks, "must be in [1, 4096]");
}

std::optional<dem::DemResult> run_liggghts_engine(const Scenario& s, const dem::DemSettings& d, const dem::RunOptions& o,
                                   const EngineOptions& e) {
  namespace lg = dem::liggghts;
  if (e.collect) return lg::read_case(o.output_dir);
  // Find the tools before writing anything: a missing install should not leave a half case.
  const lg::Toolchain tools = e.run ? lg::find_toolchain() : lg::Toolchain{};
  const lg::CasePlan p = lg::write_case(s, d, o);
  if (!o.quiet)
    std::printf("vibcon dem: LIGGGHTS case %s/ written (%d particles, %lld steps of %.4g s)\n", o.output_dir.c_str(),
                p.particles, static_cast<long long>(p.vibration_steps), p.time_step_s);
  if (!e.run) {
    if (!o.quiet)
      std::printf("  run it: cd %s && mpirun -np N liggghts -in %s -log %s\n  then:  vibcon dem --engine liggghts --collect -o %s ...\n",
                  o.output_dir.c_str(), lg::deck_file, lg::log_file, o.output_dir.c_str());
    return std::nullopt;
  }
  lg::run_case(o.output_dir, e.ranks, tools);
  return lg::read_case(o.output_dir);
}

}  // namespace vibcon::cli
