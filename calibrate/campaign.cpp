// The campaign loop with its run cache.
#include "calibrate/campaign.hpp"

#include <unistd.h>

#include <filesystem>
#include <optional>

#include "calibrate/run_key.hpp"
#include "core/folder_lock.hpp"
#include "core/input_error.hpp"
#include "core/provenance.hpp"
#include "core/run_cache_directory.hpp"
#include "core/scenario_io.hpp"
#include "core/text_file.hpp"
#include "core/units.hpp"
#include "dem/settings.hpp"

namespace vibcon::calibrate {

namespace fs = std::filesystem;

const char* run_status_name(RunStatus s) {
  switch (s) {
    case RunStatus::Cached: return "cached";
    case RunStatus::Resumed: return "resumed";
    case RunStatus::Ran: return "ran";
    case RunStatus::Failed: return "failed";
    case RunStatus::PreviouslyFailed: return "failed before";
    case RunStatus::NotRun: return "not run yet";
  }
  return "?";
}

std::string cache_key(const CampaignDesign& design, const CampaignPoint& point, const DemEngine& engine) {
  return run_key(point.scenario, design.settings, design.run, engine);
}

DataPoint point_from_result(const CampaignPoint& p, const dem::DemResult& r) {
  DataPoint d;
  d.id = p.id;
  d.source = Source::Dem;
  d.role = p.role;
  d.overrides = p.overrides;
  d.scenario = p.scenario;
  d.velocity_m_s = units::mm_to_m(r.conveying_velocity_mm_s);
  d.velocity_spread_m_s = units::mm_to_m(r.conveying_velocity_stddev_mm_s);
  d.periods = static_cast<int>(r.measured_periods);
  d.velocity_sigma_m_s = mean_sigma(d.velocity_spread_m_s, d.periods);
  // Too few measured periods leave the state undetermined: the point then observes its
  // velocity alone.
  if (r.flow_state) d.allowed_states = {*r.flow_state};
  d.dem_wall_time_s = r.wall_time_s;
  return d;
}

namespace {

constexpr const char* failed_file = "failed.json";

nlohmann::json read_json(const fs::path& p) {
  return nlohmann::json::parse(read_text_file(p.string()));
}

// Copies a settled state (a file or a folder) into the shared place under a temporary name,
// then renames it: an interrupted copy never passes for a settled bed.
// The temporary name is the process's own, so two campaigns sharing a cache never write into
// each other's copy; the one that renames second replaces an identical bed.
void share_settled_state(const fs::path& from, const fs::path& shared) {
  const fs::path partial = shared.string() + ".partial-" + std::to_string(::getpid());
  fs::remove_all(partial);
  fs::copy(from, partial, fs::copy_options::recursive);
  std::error_code ec;
  if (fs::is_directory(shared, ec)) fs::remove_all(shared, ec);
  fs::rename(partial, shared);
}

}  // namespace

CampaignOutcome run_campaign(const CampaignDesign& design, const CampaignSettings& settings,
                             const DemEngine& engine) {
  if (design.points.empty()) throw InputError(design.path + ": the design is empty");
  for (const CampaignPoint& p : design.points) check_point_for_engine(engine.name, p.id, p.scenario, design.settings, design.run);
  const fs::path cache(run_cache_directory_or_default(settings.cache_dir));
  fs::create_directories(cache / "settled");

  CampaignOutcome out;
  nlohmann::json not_run = nlohmann::json::array();
  out.dataset.name = design.name;
  out.dataset.path = design.path;
  out.dataset.base = design.base;
  for (size_t i = 0; i < design.points.size(); ++i) {
    const CampaignPoint& p = design.points[i];
    const std::string key = cache_key(design, p, engine);
    const fs::path dir = cache / key;
    RunRecord rec{p.id, key, RunStatus::Ran, 0.0, ""};
    std::optional<dem::DemResult> result;
    if (fs::exists(dir / dem::result_file)) {
      result = dem::read_dem_result(dir);
      rec.status = RunStatus::Cached;
    } else if (fs::exists(dir / failed_file) && !settings.retry_failed) {
      rec.status = RunStatus::PreviouslyFailed;
      rec.message = read_json(dir / failed_file).value("message", "");
    } else if (settings.cached_only) {
      rec.status = RunStatus::NotRun;
      rec.message = fs::exists(dir / dem::checkpoint_file) ? "in progress (checkpoint kept)" : "";
    } else if (const FolderLock lock(dir); !lock.held()) {
      rec.status = RunStatus::NotRun;
      rec.message = "running in another process";
    } else if (fs::exists(dir / dem::result_file)) {
      // Finished by another process while this one waited its turn.
      result = dem::read_dem_result(dir);
      rec.status = RunStatus::Cached;
    } else {
      fs::remove(dir / failed_file);
      dem::RunOptions o = design.run;
      o.output_dir = dir.string();
      o.quiet = true;
      o.folder_locked = true;  // this campaign holds the run's lock
      o.resume = fs::exists(dir / dem::checkpoint_file);
      const fs::path shared_bed = cache / "settled" / engine.settled_name(p.scenario, design.settings, o.seed);
      if (!o.resume && fs::exists(shared_bed)) o.settled_path = shared_bed.string();
      rec.status = o.resume ? RunStatus::Resumed : RunStatus::Ran;
      try {
        result = engine.run(p.scenario, design.settings, o);
        if (fs::exists(dir / engine.settled_state) && !fs::exists(shared_bed))
          share_settled_state(dir / engine.settled_state, shared_bed);
      } catch (const InputError&) {
        throw;  // bad input is the user's to fix, not a failed measurement
      } catch (const std::exception& e) {
        rec.status = RunStatus::Failed;
        rec.message = e.what();
        fs::create_directories(dir);
        write_file_atomically(dir / failed_file,
                              nlohmann::json{{"id", p.id}, {"message", rec.message},
                                             {"overrides", p.overrides}, {"created_utc", utc_timestamp()}}
                                      .dump(2) + "\n");
      }
    }
    if (rec.status == RunStatus::Failed || rec.status == RunStatus::PreviouslyFailed) {
      out.dataset.failed.push_back({p.id, p.overrides, rec.message});
    } else if (rec.status == RunStatus::NotRun) {
      not_run.push_back(p.id);
    } else {
      DataPoint d = point_from_result(p, *result);
      rec.wall_time_s = d.dem_wall_time_s;
      out.dataset.points.push_back(std::move(d));
    }
    out.runs.push_back(rec);
    if (settings.on_run) settings.on_run(i + 1, design.points.size(), rec);
  }
  nlohmann::json prov = provenance(design.base, design.run.seed);
  prov["campaign"] = design.path;
  prov["dem_settings"] = dem::settings_to_json(design.settings);
  prov["duration_s"] = design.run.duration_s;
  prov["engine"] = engine.name;
  prov["engine_version"] = engine.version;
  for (const auto& [k, v] : engine.run_settings.items()) prov[k] = v;
  prov["not_run"] = not_run;  // points of the design still missing from this dataset
  out.dataset.provenance = prov;
  return out;
}

}  // namespace vibcon::calibrate
