// Writing, reading and checking run manifests.
#include "calibrate/run_manifest.hpp"

#include <cmath>
#include <filesystem>
#include <sstream>

#include "calibrate/run_key.hpp"
#include "core/input_error.hpp"
#include "core/provenance.hpp"
#include "core/text_file.hpp"
#include "core/text_hash.hpp"

namespace vibcon::calibrate {

namespace fs = std::filesystem;

namespace {

constexpr const char* measured = "measured";
constexpr const char* failed = "failed";
constexpr const char* not_run = "not run";


void fill_from_cache(ManifestRun& r, const fs::path& dir) {
  const dem::DemResult result = dem::read_dem_result(dir);
  r.v_c_mm_s = result.conveying_velocity_mm_s;
  r.v_c_stddev_mm_s = result.conveying_velocity_stddev_mm_s;
  r.measured_periods = static_cast<int>(result.measured_periods);
  // An undetermined state (too few periods) is 0 here, outside 1..3, so no manifest holds it.
  r.flow_state = result.flow_state ? state_number(*result.flow_state) : 0;
  r.wall_time_s = result.wall_time_s;
  const std::string series = read_text_file((dir / dem::timeseries_file).string());
  r.timeseries_bytes = series.size();
  r.timeseries_fnv1a64 = text_hash_hex(series);
}

nlohmann::json run_to_json(const ManifestRun& r) {
  nlohmann::json j = {{"id", r.id}, {"key", r.key}, {"overrides", r.overrides},
                      {"key_inputs", r.key_inputs}, {"status", r.status}};
  if (r.status == measured) {
    j["v_c_mm_s"] = r.v_c_mm_s;
    j["v_c_stddev_mm_s"] = r.v_c_stddev_mm_s;
    j["measured_periods"] = r.measured_periods;
    j["flow_state"] = r.flow_state;
    j["wall_time_s"] = r.wall_time_s;
    j["timeseries"] = {{"file", dem::timeseries_file}, {"bytes", r.timeseries_bytes},
                       {"fnv1a64", r.timeseries_fnv1a64}};
  }
  return j;
}

struct Field {
  const std::string& where;
  const nlohmann::json& j;
  const nlohmann::json& at(const std::string& key) const {
    if (!j.is_object() || !j.contains(key)) throw InputError(where + " " + key + ": missing");
    return j.at(key);
  }
  std::string text(const std::string& key) const {
    const auto& v = at(key);
    if (!v.is_string()) throw InputError(where + " " + key + " = " + v.dump() + ": must be a string");
    return v.get<std::string>();
  }
  double number(const std::string& key) const {
    const auto& v = at(key);
    if (!v.is_number() || !std::isfinite(v.get<double>()))
      throw InputError(where + " " + key + " = " + v.dump() + ": must be a finite number");
    return v.get<double>();
  }
  int integer(const std::string& key, int lo, int hi) const {
    const auto& v = at(key);
    if (!v.is_number_integer() || v.get<long long>() < lo || v.get<long long>() > hi)
      throw InputError(where + " " + key + " = " + v.dump() + ": must be an integer in [" +
                       std::to_string(lo) + ", " + std::to_string(hi) + "]");
    return v.get<int>();
  }
};

ManifestRun run_from_json(const nlohmann::json& j, const std::string& where) {
  const Field f{where, j};
  ManifestRun r;
  r.id = f.text("id");
  r.key = f.text("key");
  r.overrides = f.at("overrides");
  r.key_inputs = f.at("key_inputs");
  r.status = f.text("status");
  if (r.status != measured && r.status != failed && r.status != not_run)
    throw InputError(where + " status = \"" + r.status + "\": must be measured, failed or not run");
  if (r.status != measured) return r;
  r.v_c_mm_s = f.number("v_c_mm_s");
  r.v_c_stddev_mm_s = f.number("v_c_stddev_mm_s");
  r.measured_periods = f.integer("measured_periods", 0, 1000000000);
  r.flow_state = f.integer("flow_state", 0, 3);  // 0: undetermined (too few periods)
  r.wall_time_s = f.number("wall_time_s");
  const std::string ts_where = where + " timeseries";
  const Field ts{ts_where, f.at("timeseries")};
  r.timeseries_bytes = static_cast<std::uint64_t>(ts.number("bytes"));
  r.timeseries_fnv1a64 = ts.text("fnv1a64");
  return r;
}

std::string differences(const ManifestRun& want, const ManifestRun& got) {
  std::ostringstream out;
  out.precision(17);
  auto note = [&](const char* what, auto a, auto b) {
    if (a == b) return;
    out << (out.tellp() > 0 ? "; " : "") << what << " " << a << " in the manifest, " << b << " in the cache";
  };
  note("v_c_mm_s", want.v_c_mm_s, got.v_c_mm_s);
  note("v_c_stddev_mm_s", want.v_c_stddev_mm_s, got.v_c_stddev_mm_s);
  note("measured_periods", want.measured_periods, got.measured_periods);
  note("flow_state", want.flow_state, got.flow_state);
  note("timeseries bytes", want.timeseries_bytes, got.timeseries_bytes);
  note("timeseries fnv1a64", want.timeseries_fnv1a64, got.timeseries_fnv1a64);
  return out.str();
}

}  // namespace

RunManifest make_run_manifest(const CampaignDesign& design, const CampaignOutcome& outcome,
                              const DemEngine& engine, const std::string& cache_dir,
                              const std::string& dataset_path) {
  RunManifest m;
  m.campaign = design.path;
  m.dataset = dataset_path;
  m.engine = engine.name;
  m.engine_version = engine.version;
  m.provenance = provenance(design.base, design.run.seed);
  for (size_t i = 0; i < design.points.size(); ++i) {
    const CampaignPoint& p = design.points[i];
    const RunRecord& rec = outcome.runs.at(i);
    ManifestRun r;
    r.id = p.id;
    r.key = rec.cache_key;
    r.overrides = p.overrides;
    r.key_inputs = run_key_json(p.scenario, design.settings, design.run, engine);
    switch (rec.status) {
      case RunStatus::Cached:
      case RunStatus::Resumed:
      case RunStatus::Ran:
        r.status = measured;
        fill_from_cache(r, fs::path(cache_dir) / rec.cache_key);
        break;
      case RunStatus::Failed:
      case RunStatus::PreviouslyFailed: r.status = failed; break;
      case RunStatus::NotRun: r.status = not_run; break;
    }
    m.runs.push_back(std::move(r));
  }
  return m;
}

nlohmann::json manifest_to_json(const RunManifest& m) {
  nlohmann::json runs = nlohmann::json::array();
  for (const ManifestRun& r : m.runs) runs.push_back(run_to_json(r));
  return {{"format", manifest_format},   {"version", manifest_format_version},
          {"campaign", m.campaign},      {"dataset", m.dataset},
          {"engine", m.engine},          {"engine_version", m.engine_version},
          {"provenance", m.provenance},  {"runs", runs}};
}

RunManifest read_run_manifest(const std::string& path) {
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(read_text_file(path));
  } catch (const nlohmann::json::parse_error& e) {
    throw InputError(path + ": not JSON (" + e.what() + ")");
  }
  const Field f{path, j};
  if (f.text("format") != manifest_format) throw InputError(path + " format: must be \"" + std::string(manifest_format) + "\"");
  if (f.integer("version", 0, 1000000) != manifest_format_version)
    throw InputError(path + " version = " + j.at("version").dump() + ": this vibcon reads version " +
                     std::to_string(manifest_format_version));
  RunManifest m;
  m.campaign = f.text("campaign");
  m.dataset = f.text("dataset");
  m.engine = f.text("engine");
  m.engine_version = f.text("engine_version");
  m.provenance = f.at("provenance");
  const auto& runs = f.at("runs");
  if (!runs.is_array()) throw InputError(path + " runs: must be an array");
  for (size_t i = 0; i < runs.size(); ++i)
    m.runs.push_back(run_from_json(runs[i], path + " runs[" + std::to_string(i) + "]"));
  return m;
}

bool manifest_file_holds(const std::string& path, const RunManifest& m) {
  std::error_code ec;
  if (!fs::exists(path, ec)) return false;
  try {
    nlohmann::json held = nlohmann::json::parse(read_text_file(path));
    nlohmann::json now = manifest_to_json(m);
    held.erase("provenance");
    now.erase("provenance");
    // Wall times are measurements of the machine, not of the physics.
    for (auto* j : {&held, &now})
      for (auto& r : (*j)["runs"]) r.erase("wall_time_s");
    return held == now;
  } catch (const std::exception&) {
    return false;
  }
}

const char* cache_match_name(CacheMatch m) {
  switch (m) {
    case CacheMatch::Matches: return "matches";
    case CacheMatch::Missing: return "missing";
    case CacheMatch::Failed: return "failed";
    case CacheMatch::Differs: return "differs";
    case CacheMatch::NotMeasured: return "not measured";
  }
  return "?";
}

std::vector<CacheCheck> check_cache(const RunManifest& m, const std::string& cache_dir) {
  std::vector<CacheCheck> out;
  for (const ManifestRun& want : m.runs) {
    CacheCheck c{want.id, want.key, CacheMatch::Matches, ""};
    const fs::path dir = fs::path(cache_dir) / want.key;
    if (want.status != measured) {
      c.match = CacheMatch::NotMeasured;
      c.detail = "the manifest records it as " + want.status;
    } else if (fs::exists(dir / "failed.json")) {
      c.match = CacheMatch::Failed;
    } else if (!fs::exists(dir / dem::result_file) || !fs::exists(dir / dem::timeseries_file)) {
      c.match = CacheMatch::Missing;
    } else {
      ManifestRun got = want;
      fill_from_cache(got, dir);
      c.detail = differences(want, got);
      if (!c.detail.empty()) c.match = CacheMatch::Differs;
    }
    out.push_back(std::move(c));
  }
  return out;
}

void check_campaign_matches_manifest(const CampaignDesign& design, const DemEngine& engine,
                                     const RunManifest& m, const std::string& manifest_path) {
  if (design.points.size() != m.runs.size())
    throw InputError(manifest_path + ": records " + std::to_string(m.runs.size()) + " runs, but " + design.path +
                     " now expands to " + std::to_string(design.points.size()) + " points");
  for (size_t i = 0; i < m.runs.size(); ++i) {
    const CampaignPoint& p = design.points[i];
    const std::string key = cache_key(design, p, engine);
    if (p.id != m.runs[i].id || key != m.runs[i].key)
      throw InputError(manifest_path + " runs[" + std::to_string(i) + "]: records " + m.runs[i].id + " with key " +
                       m.runs[i].key + ", but " + design.path + " now gives " + p.id + " with key " + key +
                       " (the campaign file, the key reference or the engine's physics version changed)");
  }
}

}  // namespace vibcon::calibrate
