// `vibcon campaign`: a DEM engine (embedded, or LIGGGHTS with --engine liggghts) over a design
// of experiments from a campaign file, each run cached (restarts redo nothing finished and
// resume the run in progress), progress with an ETA over the whole campaign, failed runs
// recorded; writes the dataset JSON and, when asked, the run manifest behind it.
#include <cstdio>
#include <memory>
#include <optional>

#include "calibrate/campaign.hpp"
#include "calibrate/run_manifest.hpp"
#include "cli/commands.hpp"
#include "cli/option_names.hpp"
#include "core/input_error.hpp"
#include "core/progress.hpp"
#include "core/run_cache_directory.hpp"
#include "core/text_file.hpp"
#include "core/units.hpp"

namespace vibcon::cli {

namespace {

struct CampaignOptionsCli {
  std::string campaign_path;
  std::string cache_dir;
  std::string output;
  std::string manifest;  // empty: none written
  bool retry_failed = false;
  bool cached_only = false;
  bool quiet = false;
  bool list = false;
  int threads = 0;  // 0: the campaign file's
  std::string engine = calibrate::embedded_engine_name;
  std::optional<int> ranks;  // liggghts: MPI ranks per run
};

void check_engine_options(const CampaignOptionsCli& o) {
  naming_options({{"engine", "--engine"}}, [&] { calibrate::check_engine_name(o.engine); });
  const bool liggghts = o.engine == calibrate::liggghts_engine_name;
  if (o.ranks && !liggghts) throw InputError("--np: MPI ranks belong to --engine liggghts (the embedded engine takes --threads)");
  if (o.threads != 0 && liggghts) throw InputError("--threads: OpenMP threads belong to the embedded engine (LIGGGHTS takes --np)");
  if (o.threads < 0 || o.threads > 256) throw_bad_field("--threads", o.threads, "must be in [0, 256]");
}

void run(const CampaignOptionsCli& o) {
  check_engine_options(o);
  calibrate::CampaignDesign design = calibrate::read_campaign(o.campaign_path);
  if (o.threads > 0) design.run.threads = o.threads;
  // Every point must suit the engine before LIGGGHTS is looked for or anything is written.
  for (const auto& p : design.points)
    calibrate::check_point_for_engine(o.engine, p.id, p.scenario, design.settings, design.run);
  if (!o.list) require_writable_output("--output", o.output);
  if (!o.list && !o.manifest.empty()) require_writable_output("--manifest", o.manifest);
  calibrate::DemEngine engine;
  naming_options({{"mpi_ranks", "--np"}}, [&] {
    engine = o.engine == calibrate::liggghts_engine_name ? calibrate::liggghts_engine(o.ranks.value_or(2))
                                                         : calibrate::embedded_engine();
  });
  if (o.list) {
    for (const auto& p : design.points)
      std::printf("%-14s %-6s %s  %s\n", p.id.c_str(), calibrate::role_name(p.role),
                  calibrate::cache_key(design, p, engine).c_str(), p.overrides.dump().c_str());
    return;
  }
  if (!o.quiet) std::printf("vibcon campaign: %zu points, engine %s %s\n", design.points.size(), engine.name.c_str(), engine.version.c_str());
  calibrate::CampaignSettings cs;
  cs.cache_dir = run_cache_directory_or_default(o.cache_dir);
  cs.retry_failed = o.retry_failed;
  cs.cached_only = o.cached_only;
  Progress progress(static_cast<double>(design.points.size()), "runs", o.quiet);
  cs.on_run = [&](size_t done, size_t total, const calibrate::RunRecord& r) {
    progress.update(static_cast<double>(done), r.id);
    if (o.quiet) return;
    std::fprintf(stdout, "[%zu/%zu] %-14s %-13s %s%s\n", done, total, r.id.c_str(),
                 calibrate::run_status_name(r.status), r.cache_key.c_str(),
                 r.message.empty() ? "" : ("  " + r.message).c_str());
    std::fflush(stdout);
  };
  auto out = calibrate::run_campaign(design, cs, engine);
  progress.finish();
  if (!o.manifest.empty()) out.dataset.provenance["manifest"] = o.manifest;
  // A dataset remade from the same runs keeps its file: a new timestamp and commit in the
  // provenance alone would show as a change to data under version control.
  const nlohmann::json dataset = calibrate::dataset_to_json(out.dataset);
  const bool unchanged = calibrate::dataset_file_holds(o.output, dataset);
  if (!unchanged) write_file_atomically(o.output, dataset.dump(2) + "\n");
  if (!o.manifest.empty()) {
    const calibrate::RunManifest m = calibrate::make_run_manifest(design, out, engine, cs.cache_dir, o.output);
    if (!calibrate::manifest_file_holds(o.manifest, m))
      write_file_atomically(o.manifest, calibrate::manifest_to_json(m).dump(2) + "\n");
  }
  if (o.quiet) return;
  std::printf("vibcon campaign: %zu runs, %zu measured, %zu failed, %zu not run yet; dataset %s%s\n", out.runs.size(),
              out.dataset.points.size(), out.dataset.failed.size(),
              out.runs.size() - out.dataset.points.size() - out.dataset.failed.size(), o.output.c_str(),
              unchanged ? " (unchanged: the same runs as the file already held)" : "");
  for (const auto& f : out.dataset.failed) std::printf("  failed %s: %s\n", f.id.c_str(), f.message.c_str());
}

}  // namespace

void register_campaign_command(CLI::App& app) {
  auto o = std::make_shared<CampaignOptionsCli>();
  CLI::App* cmd = app.add_subcommand("campaign", "Run a DEM engine over a design of experiments (cached, resumable) and write the dataset");
  cmd->add_option("campaign", o->campaign_path, "Campaign file (TOML; see the docs/calibration-and-verification.md)")->required();
  cmd->add_option("--cache", o->cache_dir,
                  "Run cache folder: one subfolder per run, named by its key (default $VIBCON_CACHE_DIR, "
                  "else $XDG_CACHE_HOME/vibcon/dem-runs, else ~/.cache/vibcon/dem-runs)");
  cmd->add_option("--manifest", o->manifest, "Run manifest JSON to write beside the dataset (docs/data-and-caches.md)");
  cmd->add_option("-o,--output", o->output, "Dataset JSON to write")->required();
  cmd->add_flag("--retry-failed", o->retry_failed, "Run again the points that failed before");
  cmd->add_flag("--cached-only", o->cached_only, "Run nothing: write the dataset of the runs finished so far");
  cmd->add_option("--engine", o->engine, "DEM engine: embedded (this program) or liggghts (LIGGGHTS through mpirun)")->capture_default_str();
  cmd->add_option("--np", o->ranks, "liggghts: MPI ranks per run, in [1, 4096] (default 2)");
  cmd->add_option("--threads", o->threads, "embedded: OpenMP threads per run (default: the campaign file's)");
  cmd->add_flag("--list", o->list, "Print the expanded points and their cache keys, run nothing");
  cmd->add_flag("-q,--quiet", o->quiet, "No progress line and no per-run lines");
  cmd->callback([o] { run(*o); });
}

}  // namespace vibcon::cli
