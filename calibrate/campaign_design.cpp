// Reading campaign files and expanding their groups into DEM run points.
#include "calibrate/campaign_design.hpp"

#include <algorithm>
#include <filesystem>
#include <iomanip>
#include <numeric>
#include <random>
#include <set>
#include <sstream>

#include "calibrate/point_overrides.hpp"
#include "core/data_paths.hpp"
#include "core/input_error.hpp"
#include "core/scenario_io.hpp"
#include "core/toml_reader.hpp"
#include "core/units.hpp"
#include "dem/settings_table.hpp"

namespace vibcon::calibrate {

namespace fs = std::filesystem;

std::vector<std::vector<double>> latin_hypercube(int n, const std::vector<std::pair<double, double>>& ranges,
                                                 std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> uniform(0.0, 1.0);
  std::vector<std::vector<double>> samples(n, std::vector<double>(ranges.size()));
  for (size_t k = 0; k < ranges.size(); ++k) {
    std::vector<int> strata(n);
    std::iota(strata.begin(), strata.end(), 0);
    // Fisher-Yates by hand: std::shuffle's algorithm is not fixed by the standard.
    for (int i = n - 1; i > 0; --i) std::swap(strata[i], strata[static_cast<int>(uniform(rng) * (i + 1)) % (i + 1)]);
    const auto [lo, hi] = ranges[k];
    for (int i = 0; i < n; ++i) samples[i][k] = lo + (hi - lo) * (strata[i] + uniform(rng)) / n;
  }
  return samples;
}

namespace {

// TOML value -> JSON override value, checked for the kinds overrides take.
nlohmann::json override_value(const toml::value& v, const std::string& where) {
  if (v.is_boolean()) return v.as_boolean();
  if (v.is_integer()) return static_cast<double>(v.as_integer());
  if (v.is_floating()) return v.as_floating();
  throw InputError(where + ": must be a number (or true/false for smooth_floor)");
}

nlohmann::json override_table(const toml::value& t, const std::string& where) {
  if (!t.is_table()) throw InputError(where + ": must be a table of NAME = value");
  nlohmann::json j = nlohmann::json::object();
  for (const auto& [k, v] : t.as_table()) {
    if (!is_override_name(k)) {
      std::string known;
      for (const auto& n : override_names()) known += (known.empty() ? "" : ", ") + n;
      throw InputError(where + " " + k + ": unknown variable; known: " + known);
    }
    j[k] = override_value(v, where + " " + k);
  }
  return j;
}

// The DEM settings come from their table (dem/settings_table.hpp); the run's own keys follow.
void read_dem_table(TomlTable t, dem::DemSettings& d, dem::RunOptions& o) {
  dem::read_dem_settings(t, d);
  o.duration_s = t.number("duration_s", o.duration_s);
  o.output_interval_s = t.number("output_interval_s", o.output_interval_s);
  o.checkpoint_interval_s = t.number("checkpoint_interval_s", o.checkpoint_interval_s);
  o.threads = static_cast<int>(t.integer("threads", o.threads));
  t.reject_unknown_keys();
}

std::string point_id(const std::string& group, size_t i, size_t n) {
  std::ostringstream id;
  id << group << '-' << std::setw(n >= 100 ? 3 : 2) << std::setfill('0') << i + 1;
  return id.str();
}

}  // namespace

namespace {

// The campaign's own keys: its name, base scenario, seed and DEM settings.
void read_campaign_header(const toml::value& root, const std::string& path, CampaignDesign& c) {
  static const std::set<std::string> top_keys = {"name", "base_scenario", "seed", "dem", "defaults", "group"};
  for (const auto& [k, v] : root.as_table())
    if (!top_keys.count(k)) throw InputError(path + " " + k + ": unknown key; known: name, base_scenario, seed, dem, defaults, group");
  c.name = root.contains("name") ? toml::find<std::string>(root, "name") : fs::path(path).stem().string();
  if (root.contains("base_scenario")) {
    const fs::path p = toml::find<std::string>(root, "base_scenario");
    const fs::path beside = fs::path(path).parent_path() / p;
    c.base = read_scenario_file(p.is_absolute() ? p.string() : fs::exists(beside) ? beside.string() : data_file(p).string());
  } else {
    c.base = read_scenario_file(default_scenario_path().string());
  }
  if (root.contains("seed")) {
    const auto seed = toml::find<toml::integer>(root, "seed");
    if (seed < 0) throw_bad_field(path + " seed", static_cast<double>(seed), "must be >= 0");
    c.run.seed = static_cast<std::uint64_t>(seed);
  }
  c.run.quiet = true;
  c.run.checkpoint_interval_s = 0.02;
  if (root.contains("dem")) read_dem_table(TomlTable(root.at("dem"), path, "dem"), c.settings, c.run);
}

// A group's latin_hypercube points over its ranges, drawn with the group's seed or else the
// campaign's.
std::vector<nlohmann::json> latin_hypercube_points(const toml::value& g, const std::string& where,
                                                   std::uint64_t campaign_seed) {
  const auto n = toml::find<toml::integer>(g, "latin_hypercube");
  if (n < 1 || n > 10000) throw_bad_field(where + " latin_hypercube", static_cast<double>(n), "must be in [1, 10000]");
  if (!g.contains("ranges") || !g.at("ranges").is_table() || g.at("ranges").as_table().empty())
    throw InputError(where + ": latin_hypercube needs ranges = {NAME = [lower, upper], ...}");
  std::vector<std::string> vars;
  std::vector<std::pair<double, double>> ranges;
  for (const auto& [k, v] : g.at("ranges").as_table()) {
    if (!is_override_name(k) || k == "smooth_floor" || k == "particle_count")
      throw InputError(where + " ranges " + k + ": not a continuous variable");
    const auto r = toml::get<std::vector<double>>(v);
    if (r.size() != 2 || !(r[0] < r[1])) throw InputError(where + " ranges " + k + ": must be [lower, upper] with lower < upper");
    vars.push_back(k);
    ranges.push_back({r[0], r[1]});
  }
  const std::uint64_t seed = g.contains("seed") ? static_cast<std::uint64_t>(toml::find<toml::integer>(g, "seed")) : campaign_seed;
  std::vector<nlohmann::json> points;
  for (const auto& sample : latin_hypercube(static_cast<int>(n), ranges, seed)) {
    nlohmann::json p = nlohmann::json::object();
    for (size_t k = 0; k < vars.size(); ++k) p[vars[k]] = std::round(sample[k] * 1e6) / 1e6;
    points.push_back(p);
  }
  return points;
}

// A group's own overrides per point: its listed points, then its latin hypercube.
std::vector<nlohmann::json> group_points(const toml::value& g, const std::string& where, std::uint64_t campaign_seed) {
  std::vector<nlohmann::json> own;
  if (g.contains("points")) {
    if (!g.at("points").is_array()) throw InputError(where + " points: must be an array of tables");
    for (const auto& p : g.at("points").as_array()) own.push_back(override_table(p, where + " points"));
  }
  if (g.contains("latin_hypercube"))
    for (const auto& p : latin_hypercube_points(g, where, campaign_seed)) own.push_back(p);
  if (own.empty()) throw InputError(where + ": no points (give points or latin_hypercube)");
  return own;
}

// One [[group]]: its points, each with the defaults, the group's fixed values and its own
// overrides applied to the base scenario, checked against the DEM settings as they are added.
void read_group(const toml::value& g, const std::string& path, const nlohmann::json& defaults,
                std::set<std::string>& names, CampaignDesign& c) {
  const std::string gname = g.contains("name") ? toml::find<std::string>(g, "name") : "";
  const std::string where = path + " [[group]] " + (gname.empty() ? "(no name)" : gname);
  if (gname.empty()) throw InputError(where + ": name missing");
  if (!names.insert(gname).second) throw InputError(where + ": name used twice");
  static const std::set<std::string> group_keys = {"name", "role", "points", "latin_hypercube", "ranges", "fixed", "seed"};
  for (const auto& [k, v] : g.as_table())
    if (!group_keys.count(k)) throw InputError(where + " " + k + ": unknown key; known: name, role, points, latin_hypercube, ranges, fixed, seed");
  const std::string role = g.contains("role") ? toml::find<std::string>(g, "role") : "fit";
  if (role != "fit" && role != "verify") throw InputError(where + " role = \"" + role + "\": must be \"fit\" or \"verify\"");
  nlohmann::json fixed = defaults;
  if (g.contains("fixed")) fixed.update(override_table(g.at("fixed"), where + " fixed"));

  const std::vector<nlohmann::json> own = group_points(g, where, c.run.seed);
  for (size_t i = 0; i < own.size(); ++i) {
    CampaignPoint p;
    p.id = point_id(gname, i, own.size());
    p.role = role == "fit" ? Role::Fit : Role::Verify;
    p.overrides = fixed;
    p.overrides.update(own[i]);
    p.scenario = apply_overrides(c.base, p.overrides, where + " point " + p.id);
    try {
      dem::validate(c.settings, p.scenario);
    } catch (const InputError& e) {
      throw InputError(path + " point " + p.id + ": " + e.what());
    }
    c.points.push_back(std::move(p));
  }
}

CampaignDesign read_campaign_checked(const std::string& path) {
  const toml::value root = parse_toml_file(path);
  CampaignDesign c;
  c.path = path;
  read_campaign_header(root, path, c);
  const nlohmann::json defaults = root.contains("defaults") ? override_table(root.at("defaults"), path + " [defaults]")
                                                            : nlohmann::json::object();
  if (!root.contains("group") || !root.at("group").is_array() || root.at("group").as_array().empty())
    throw InputError(path + ": the design is empty: give at least one [[group]] of points");

  std::set<std::string> names;
  for (const auto& g : root.at("group").as_array()) read_group(g, path, defaults, names, c);
  dem::RunOptions check = c.run;
  check.output_dir = "(per run)";
  dem::validate(check);
  return c;
}

}  // namespace

CampaignDesign read_campaign(const std::string& path) {
  try {
    return read_campaign_checked(path);
  } catch (const toml::exception& e) {
    // A value of the wrong type (a string where a number belongs, ...): toml11 names the line.
    throw InputError(path + ": " + e.what());
  }
}

}  // namespace vibcon::calibrate
