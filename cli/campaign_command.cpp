// `vibcon campaign`: a DEM engine (embedded, or LIGGGHTS with --engine liggghts) over a design
// of experiments from a campaign file, each run cached (restarts redo nothing finished and
// resume the run in progress), progress with an ETA over the whole campaign, failed runs
// recorded; writes the dataset JSON and, when asked, the run manifest behind it. On a cluster,
// --shard I/N runs one part of the points into the shared cache and --merge builds the dataset
// from the cache once every part has finished (calibrate/campaign_shard.hpp). On one machine,
// --jobs runs that many points at once, each in a process of its own (by default as many as
// the cores allow at the runs' thread count: two one-thread runs outpace one two-thread run).
#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <thread>
#include <memory>
#include <optional>

#include "calibrate/campaign.hpp"
#include "calibrate/campaign_shard.hpp"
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
  std::string shard;  // "I/N"; empty: every point
  bool merge = false;
  int threads = 0;  // 0: the campaign file's
  int jobs = 0;     // points run at once; 0: the cores over the threads per run
  std::string engine = calibrate::embedded_engine_name;
  std::optional<int> ranks;  // liggghts: MPI ranks per run
};

void check_engine_options(const CampaignOptionsCli& o) {
  naming_options({{"engine", "--engine"}}, [&] { calibrate::check_engine_name(o.engine); });
  const bool liggghts = o.engine == calibrate::liggghts_engine_name;
  if (o.ranks && !liggghts) throw InputError("--np: MPI ranks belong to --engine liggghts (the embedded engine takes --threads)");
  if (o.threads != 0 && liggghts) throw InputError("--threads: OpenMP threads belong to the embedded engine (LIGGGHTS takes --np)");
  if (o.threads < 0 || o.threads > 256) throw_bad_field("--threads", o.threads, "must be in [0, 256]");
  if (o.jobs < 0 || o.jobs > 256) throw_bad_field("--jobs", o.jobs, "must be in [0, 256]");
  if (o.jobs > 1 && liggghts)
    throw InputError("--jobs: LIGGGHTS runs one point at a time over its MPI ranks (--np); run shards for more");
}

// A shard writes runs only; the merge runs nothing. Options that contradict either are refused.
void check_shard_options(const CampaignOptionsCli& o) {
  if (!o.shard.empty()) {
    if (o.merge) throw InputError("--merge: builds the dataset of all shards; it takes no --shard");
    if (!o.output.empty() || !o.manifest.empty())
      throw InputError("--output: a shard writes no dataset or manifest, only its runs into the cache; "
                       "build the dataset with --merge -o DATASET once every shard has finished");
    if (o.cached_only) throw InputError("--cached-only: a shard runs its points; use --merge to read the cache");
  } else if (o.merge) {
    if (o.cached_only || o.retry_failed || o.list)
      throw InputError("--merge: runs nothing, so it takes no --cached-only, --retry-failed or --list");
  }
  if (o.shard.empty() && !o.list && o.output.empty()) throw InputError("--output: required (the dataset JSON to write)");
}

// The merge's refusal: every point not finished in the cache, named, so that its shard can be rerun.
std::string unfinished_message(const std::vector<calibrate::RunRecord>& missing, std::size_t total,
                               const std::string& cache_dir) {
  std::string m = "--merge: " + std::to_string(missing.size()) + " of " + std::to_string(total) +
                  " points are not finished in the cache " + cache_dir +
                  " (run their shards again); nothing written:";
  for (const auto& r : missing)
    m += "\n  " + r.id + "  " + r.cache_key + "  " + (r.message.empty() ? "not run" : r.message);
  return m;
}

// One run's line: "[done/total] id status key  message", with a prefix naming its process.
void print_run_line(const std::string& prefix, size_t done, size_t total, const calibrate::RunRecord& r) {
  std::fprintf(stdout, "[%s%zu/%zu] %-14s %-13s %s%s\n", prefix.c_str(), done, total, r.id.c_str(),
               calibrate::run_status_name(r.status), r.cache_key.c_str(),
               r.message.empty() ? "" : ("  " + r.message).c_str());
  std::fflush(stdout);
}

// How many points run at once: --jobs, else as many one-point processes as the cores hold at
// the runs' thread count, never more than the points nor when one process is asked for
// (a shard, a merge, a listing, the cache alone).
int jobs_for(const CampaignOptionsCli& o, const calibrate::CampaignDesign& design, bool one_process) {
  if (one_process || o.engine != calibrate::embedded_engine_name) return 1;
  const int cores = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  const int jobs = o.jobs > 0 ? o.jobs : std::max(1, cores / std::max(1, design.run.threads));
  return std::min(jobs, static_cast<int>(design.points.size()));
}

// Runs the design's points in `jobs` forked processes at once, process k taking shard k of
// `jobs` into the one cache (the per-run locks keep them apart), and returns when all have
// ended. std::runtime_error when one did not end well; what finished stays in the cache.
void run_points_in_processes(const calibrate::CampaignDesign& design, const calibrate::CampaignSettings& base,
                             const calibrate::DemEngine& engine, int jobs, bool quiet) {
  std::fflush(nullptr);
  std::vector<pid_t> children;
  for (int k = 1; k <= jobs; ++k) {
    const pid_t pid = ::fork();
    if (pid < 0) throw std::runtime_error("campaign: cannot start process " + std::to_string(k) + " of " + std::to_string(jobs));
    if (pid > 0) {
      children.push_back(pid);
      continue;
    }
    int rc = 0;
    try {
      calibrate::CampaignSettings cs = base;
      cs.on_run = [&](size_t done, size_t total, const calibrate::RunRecord& r) {
        if (!quiet) print_run_line("process " + std::to_string(k) + ": ", done, total, r);
      };
      calibrate::run_campaign(calibrate::shard_of(design, {k, jobs}), cs, engine);
    } catch (const InputError& e) {
      std::fprintf(stderr, "vibcon: error: %s\n", e.what());
      rc = 2;
    } catch (const std::exception& e) {
      std::fprintf(stderr, "vibcon: failed: %s\n", e.what());
      rc = 1;
    }
    std::fflush(nullptr);
    ::_exit(rc);
  }
  std::string failed;
  for (std::size_t k = 0; k < children.size(); ++k) {
    int status = 0;
    ::waitpid(children[k], &status, 0);
    if (!WIFEXITED(status) || WEXITSTATUS(status) != 0)
      failed += (failed.empty() ? "" : ", ") + std::to_string(k + 1);
  }
  if (!failed.empty())
    throw std::runtime_error("campaign: process " + failed + " of " + std::to_string(jobs) +
                             " did not end well (its message is above); the runs that finished are in the cache, "
                             "so running the campaign again goes on from there");
}

void run(const CampaignOptionsCli& o) {
  check_engine_options(o);
  check_shard_options(o);
  calibrate::CampaignDesign design = calibrate::read_campaign(o.campaign_path);
  const std::size_t all_points = design.points.size();
  std::optional<calibrate::CampaignShard> shard;
  if (!o.shard.empty()) {
    naming_options({{"shard", "--shard"}}, [&] { shard = calibrate::parse_campaign_shard(o.shard, all_points); });
    design = calibrate::shard_of(design, *shard);
  }
  if (o.threads > 0) design.run.threads = o.threads;
  // Every point must suit the engine before LIGGGHTS is looked for or anything is written.
  for (const auto& p : design.points)
    calibrate::check_point_for_engine(o.engine, p.id, p.scenario, design.settings, design.run);
  if (!o.list && !shard) require_writable_output("--output", o.output);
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
  if (!o.quiet && shard)
    std::printf("vibcon campaign: shard %d/%d, %zu of %zu points, engine %s %s\n", shard->index, shard->count,
                design.points.size(), all_points, engine.name.c_str(), engine.version.c_str());
  else if (!o.quiet)
    std::printf("vibcon campaign: %zu points, engine %s %s\n", design.points.size(), engine.name.c_str(), engine.version.c_str());
  calibrate::CampaignSettings cs;
  cs.cache_dir = run_cache_directory_or_default(o.cache_dir);
  cs.retry_failed = o.retry_failed;
  cs.cached_only = o.cached_only || o.merge;
  const int jobs = jobs_for(o, design, shard.has_value() || cs.cached_only);
  if (jobs > 1) {
    if (!o.quiet) std::printf("vibcon campaign: %d points at a time, one process each\n", jobs);
    run_points_in_processes(design, cs, engine, jobs, o.quiet);
    cs.retry_failed = false;  // a point that failed in its process just now is not run again here
  }
  Progress progress(static_cast<double>(design.points.size()), "runs", o.quiet);
  cs.on_run = [&](size_t done, size_t total, const calibrate::RunRecord& r) {
    progress.update(static_cast<double>(done), r.id);
    if (!o.quiet) print_run_line("", done, total, r);
  };
  auto out = calibrate::run_campaign(design, cs, engine);
  progress.finish();
  if (shard) {
    if (!o.quiet)
      std::printf("vibcon campaign: shard %d/%d: %zu runs, %zu measured, %zu failed, %zu not run yet; no dataset "
                  "(--merge builds it once every shard has finished)\n",
                  shard->index, shard->count, out.runs.size(), out.dataset.points.size(), out.dataset.failed.size(),
                  out.runs.size() - out.dataset.points.size() - out.dataset.failed.size());
    return;
  }
  if (o.merge) {
    const auto missing = calibrate::unfinished_runs(out);
    if (!missing.empty()) throw std::runtime_error(unfinished_message(missing, out.runs.size(), cs.cache_dir));
  }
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
  cmd->add_option("-o,--output", o->output, "Dataset JSON to write (required, except with --shard or --list)");
  cmd->add_flag("--retry-failed", o->retry_failed, "Run again the points that failed before");
  cmd->add_flag("--cached-only", o->cached_only, "Run nothing: write the dataset of the runs finished so far");
  cmd->add_option("--engine", o->engine, "DEM engine: embedded (this program) or liggghts (LIGGGHTS through mpirun)")->capture_default_str();
  cmd->add_option("--np", o->ranks, "liggghts: MPI ranks per run, in [1, 4096] (default 2)");
  cmd->add_option("--threads", o->threads, "embedded: OpenMP threads per run (default: the campaign file's)");
  cmd->add_option("--jobs", o->jobs,
                  "embedded: points run at once, each in its own process, in [1, 256] (default: the cores over "
                  "the threads per run)");
  cmd->add_option("--shard", o->shard,
                  "I/N: run only points I, I+N, I+2N, ... (I in 1..N, 1-based as SLURM_ARRAY_TASK_ID of "
                  "--array=1-N) into the cache; writes no dataset (see --merge)");
  cmd->add_flag("--merge", o->merge,
                "Run nothing: build the dataset from the cache once every shard has finished; exit 1 naming "
                "the points that have not");
  cmd->add_flag("--list", o->list, "Print the expanded points and their cache keys, run nothing");
  cmd->add_flag("-q,--quiet", o->quiet, "No progress line and no per-run lines");
  cmd->callback([o] { run(*o); });
}

}  // namespace vibcon::cli
