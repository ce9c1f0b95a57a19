// A LIGGGHTS run in a campaign's run folder.
#include "dem/liggghts/folder_run.hpp"

#include <filesystem>

#include "core/input_error.hpp"
#include "core/text_file.hpp"
#include "dem/liggghts/case.hpp"
#include "dem/liggghts/reader.hpp"

namespace vibcon::dem::liggghts {

namespace fs = std::filesystem;

DemResult run_in_folder(const Scenario& s, const DemSettings& d, const RunOptions& o, int ranks,
                             const Toolchain& tools) {
  const fs::path dir(o.output_dir);
  if (fs::exists(dir / result_file))
    throw InputError("--output-dir " + o.output_dir + " already holds a run: give another directory");
  RunOptions in_case = o;
  in_case.output_dir = (dir / folder_case).string();
  plan_case(s, d, in_case);  // the plan's bad input before anything is removed
  fs::remove_all(in_case.output_dir);
  fs::create_directories(dir);
  write_case(s, d, in_case);
  run_case(in_case.output_dir, ranks, tools);
  const DemResult r = read_case(in_case.output_dir);
  // The result last: its presence is what marks the run as finished.
  write_file_atomically(dir / timeseries_file, read_text_file((fs::path(in_case.output_dir) / timeseries_file).string()));
  write_dem_result(dir, r);
  return r;
}

}  // namespace vibcon::dem::liggghts
