// One LIGGGHTS run kept in a folder the way the embedded engine keeps its runs, for campaigns:
// the case folder is <dir>/liggghts, and <dir> gets the result.json and timeseries.csv the
// embedded engine would write there. A settled heap of the run is <dir>/liggghts/settled.
#pragma once
#include "dem/result.hpp"

#include "core/scenario.hpp"
#include "dem/liggghts/runner.hpp"
#include "dem/run.hpp"
#include "dem/settings.hpp"

namespace vibcon::dem::liggghts {

inline constexpr const char* folder_case = "liggghts";

// Writes, runs (mpirun with `ranks`) and reads back the case of s in o.output_dir/liggghts,
// starting from o.settled_path when given. LIGGGHTS runs keep no checkpoint, so a case folder
// left there by an interrupted or failed run is removed and the run starts over.
// InputError for bad input or a folder that already holds a result; std::runtime_error when
// LIGGGHTS fails (with the end of its output) or its output is incomplete.
DemResult run_in_folder(const Scenario& s, const DemSettings& d, const RunOptions& o, int ranks,
                             const Toolchain& tools);

}  // namespace vibcon::dem::liggghts
