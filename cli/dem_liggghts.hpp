// The `--engine liggghts` options of `vibcon dem`: write the case folder, run it with mpirun,
// or read back a case that ran elsewhere (a cluster).
#pragma once
#include <CLI/CLI.hpp>
#include <optional>
#include <string>


#include "core/scenario.hpp"
#include "dem/run.hpp"
#include "dem/settings.hpp"

namespace vibcon::cli {

struct EngineOptions {
  std::string engine = "embedded";  // or "liggghts"
  bool run = false;                 // liggghts: run the written case with mpirun
  bool collect = false;             // liggghts: only read back the case in --output-dir
  int ranks = 2;                    // liggghts: MPI ranks
};

void add_engine_options(CLI::App& cmd, EngineOptions& e);
// InputError when LIGGGHTS-only options are given to the embedded engine or the engine is unknown.
void validate(const EngineOptions& e);

// Writes (and with --run runs and reads) the LIGGGHTS case; returns the result, or none when
// only the case was written.
std::optional<dem::DemResult> run_liggghts_engine(const Scenario& s, const dem::DemSettings& d, const dem::RunOptions& o,
                                   const EngineOptions& e);

}  // namespace vibcon::cli
