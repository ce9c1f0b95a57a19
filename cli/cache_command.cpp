// `vibcon cache`: the DEM run cache outside the tree. `path` prints where it is; `check` holds
// a cache against run manifests (data/manifests/) run by run; `rebuild` reruns the campaigns
// behind manifests into the cache (finished runs are kept, the run in progress resumes) and
// then checks it.
#include <cstdio>
#include <filesystem>
#include <memory>
#include <stdexcept>
#include <vector>

#include "calibrate/campaign.hpp"
#include "calibrate/run_manifest.hpp"
#include "cli/commands.hpp"
#include "core/data_paths.hpp"
#include "core/input_error.hpp"
#include "core/progress.hpp"
#include "core/run_cache_directory.hpp"

namespace vibcon::cli {

namespace {

namespace fs = std::filesystem;

struct CacheOptionsCli {
  std::vector<std::string> manifests;
  std::string cache_dir;
  int threads = 0;  // 0: the campaign file's
  int ranks = 2;    // liggghts manifests
  bool quiet = false;
};

// A manifest names its campaign as it was given (relative to the working folder then, most
// often the repository root); an installed tree or another folder finds it in the data folder.
std::string campaign_file_of(const calibrate::RunManifest& m, const std::string& manifest_path) {
  std::error_code ec;
  if (fs::exists(m.campaign, ec)) return m.campaign;
  const fs::path in_data = data_directory() / "campaigns" / fs::path(m.campaign).filename();
  if (fs::exists(in_data, ec)) return in_data.string();
  throw InputError(manifest_path + " campaign = \"" + m.campaign + "\": not found here nor in " +
                   (data_directory() / "campaigns").string());
}

calibrate::DemEngine engine_of(const calibrate::RunManifest& m, int ranks) {
  if (m.engine == calibrate::liggghts_engine_name) return calibrate::liggghts_engine(ranks);
  calibrate::check_engine_name(m.engine);
  return calibrate::embedded_engine();
}

// Prints the check of one manifest; returns the number of measured runs that do not match.
size_t print_check(const std::string& manifest_path, const calibrate::RunManifest& m, const std::string& cache) {
  const auto checks = calibrate::check_cache(m, cache);
  size_t matches = 0, bad = 0;
  for (const auto& c : checks) {
    if (c.match == calibrate::CacheMatch::Matches) ++matches;
    if (c.match == calibrate::CacheMatch::Missing || c.match == calibrate::CacheMatch::Differs ||
        c.match == calibrate::CacheMatch::Failed)
      ++bad;
  }
  std::printf("%s: %zu runs, %zu match the cache, %zu do not\n", manifest_path.c_str(), checks.size(), matches, bad);
  for (const auto& c : checks)
    if (c.match != calibrate::CacheMatch::Matches)
      std::printf("  %-14s %-12s %s%s\n", c.id.c_str(), calibrate::cache_match_name(c.match), c.key.c_str(),
                  c.detail.empty() ? "" : ("  " + c.detail).c_str());
  return bad;
}

void check(const CacheOptionsCli& o) {
  const std::string cache = run_cache_directory_or_default(o.cache_dir);
  std::vector<calibrate::RunManifest> manifests;
  for (const auto& p : o.manifests) manifests.push_back(calibrate::read_run_manifest(p));
  size_t bad = 0;
  for (size_t i = 0; i < manifests.size(); ++i) bad += print_check(o.manifests[i], manifests[i], cache);
  if (bad > 0) throw std::runtime_error("cache " + cache + ": " + std::to_string(bad) + " runs missing or different");
}

void rebuild(const CacheOptionsCli& o) {
  if (o.threads < 0 || o.threads > 256) throw_bad_field("--threads", o.threads, "must be in [0, 256]");
  const std::string cache = run_cache_directory_or_default(o.cache_dir);
  // Every manifest is read and matched against its campaign file before anything runs.
  struct Job {
    std::string path;
    calibrate::RunManifest manifest;
    calibrate::CampaignDesign design;
  };
  std::vector<Job> jobs;
  for (const auto& p : o.manifests) {
    Job j{p, calibrate::read_run_manifest(p), {}};
    j.design = calibrate::read_campaign(campaign_file_of(j.manifest, p));
    if (o.threads > 0) j.design.run.threads = o.threads;
    calibrate::check_campaign_matches_manifest(j.design, engine_of(j.manifest, o.ranks), j.manifest, p);
    jobs.push_back(std::move(j));
  }
  size_t total = 0;
  for (const auto& j : jobs) total += j.design.points.size();
  Progress progress(static_cast<double>(total), "runs", o.quiet);
  size_t done_before = 0, bad = 0;
  for (const auto& j : jobs) {
    calibrate::CampaignSettings cs;
    cs.cache_dir = cache;
    cs.on_run = [&](size_t done, size_t, const calibrate::RunRecord& r) {
      progress.update(static_cast<double>(done_before + done), r.id);
    };
    calibrate::run_campaign(j.design, cs, engine_of(j.manifest, o.ranks));
    done_before += j.design.points.size();
    bad += print_check(j.path, j.manifest, cache);
  }
  progress.finish();
  if (bad > 0) throw std::runtime_error("cache " + cache + ": " + std::to_string(bad) + " runs missing or different after the rebuild");
}

void add_common(CLI::App* cmd, CacheOptionsCli& o) {
  cmd->add_option("manifests", o.manifests, "Run manifests (data/manifests/*.json)")->required();
  cmd->add_option("--cache", o.cache_dir, "Run cache folder (default: vibcon cache path)");
}

}  // namespace

void register_cache_command(CLI::App& app) {
  CLI::App* cmd = app.add_subcommand("cache", "The DEM run cache: where it is, check it against the run manifests, rebuild it");
  cmd->require_subcommand(1);

  CLI::App* path = cmd->add_subcommand("path", "Print the default run cache folder");
  path->callback([] { std::printf("%s\n", default_run_cache_directory().string().c_str()); });

  auto oc = std::make_shared<CacheOptionsCli>();
  CLI::App* chk = cmd->add_subcommand("check", "Hold the cache against run manifests: each run present, same result and time series");
  add_common(chk, *oc);
  chk->callback([oc] { check(*oc); });

  auto orb = std::make_shared<CacheOptionsCli>();
  CLI::App* rb = cmd->add_subcommand("rebuild", "Rerun the campaigns behind run manifests into the cache, then check it");
  add_common(rb, *orb);
  rb->add_option("--threads", orb->threads, "embedded: OpenMP threads per run (default: the campaign file's)");
  rb->add_option("--np", orb->ranks, "liggghts: MPI ranks per run (default 2)");
  rb->add_flag("-q,--quiet", orb->quiet, "No progress line");
  rb->callback([orb] { rebuild(*orb); });
}

}  // namespace vibcon::cli
