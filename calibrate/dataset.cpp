// Reading, checking and writing calibration datasets.
#include "calibrate/dataset.hpp"

#include <cmath>
#include <filesystem>
#include <set>

#include "calibrate/point_overrides.hpp"
#include "core/text_hash.hpp"
#include "core/data_paths.hpp"
#include "core/input_error.hpp"
#include "core/provenance.hpp"
#include "core/scenario_io.hpp"
#include "core/text_file.hpp"
#include "core/units.hpp"

namespace vibcon::calibrate {

const char* source_name(Source s) { return s == Source::Dem ? "dem" : "experiment"; }
const char* role_name(Role r) { return r == Role::Fit ? "fit" : "verify"; }

std::string dataset_dem_engine(const Dataset& d) {
  if (!d.provenance.is_object()) return "";
  if (d.provenance.contains("engine") && d.provenance["engine"].is_string()) {
    const std::string version = d.provenance.value("engine_version", "");
    return d.provenance["engine"].get<std::string>() + (version.empty() ? "" : " " + version);
  }
  // Campaigns recorded no engine while the embedded DEM was the only one.
  return d.provenance.contains("campaign") ? "embedded" : "";
}

double mean_sigma(double spread, int periods) {
  return periods > 0 ? spread / std::sqrt(static_cast<double>(periods)) : spread;
}

double velocity_for_rate(double rate_per_s, const Scenario& s) {
  // R_c is linear in v_c once conveyed: evaluate the slope at a velocity well inside State 3.
  const double probe_m_s = 1e-3;
  return rate_per_s * probe_m_s / conveying_rate_per_s(probe_m_s, s);
}

namespace {

const std::set<std::string> point_keys = {
    "id",      "source",          "role",    "overrides",       "v_c_mm_s",  "v_c_spread_mm_s",
    "periods", "rate_per_s",      "rate_spread_per_s", "state", "states",    "weight",
    "dem_wall_time_s", "scenario_hash", "note", "cache_key"};

struct Where {
  std::string text;
  std::string at(const std::string& key) const { return text + " " + key; }
};

double number(const nlohmann::json& p, const std::string& key, const Where& w) {
  const auto& v = p.at(key);
  if (!v.is_number() || !std::isfinite(v.get<double>()))
    throw InputError(w.at(key) + " = " + v.dump() + ": must be a finite number");
  return v.get<double>();
}

std::string text(const nlohmann::json& p, const std::string& key, const Where& w) {
  const auto& v = p.at(key);
  if (!v.is_string()) throw InputError(w.at(key) + " = " + v.dump() + ": must be a string");
  return v.get<std::string>();
}

[[noreturn]] void missing(const Where& w, const std::string& key, const std::string& why) {
  throw InputError(w.at(key) + ": missing (" + why + ")");
}

FlowState state_from(const nlohmann::json& v, const Where& w, const std::string& key) {
  if (!v.is_number_integer() || v.get<int>() < 1 || v.get<int>() > 3)
    throw InputError(w.at(key) + " = " + v.dump() + ": a flow state is 1, 2 or 3");
  return static_cast<FlowState>(v.get<int>());
}

DataPoint parse_point(const nlohmann::json& p, const Scenario& base, const Where& w) {
  if (!p.is_object()) throw InputError(w.text + ": must be an object");
  for (const auto& [key, value] : p.items())
    if (!point_keys.count(key)) throw InputError(w.at(key) + ": unknown field");
  DataPoint d;
  if (!p.contains("id")) missing(w, "id", "every point needs a name");
  d.id = text(p, "id", w);
  const Where wp{w.text + " (" + d.id + ")"};
  if (!p.contains("source")) missing(wp, "source", "\"dem\" or \"experiment\"");
  const std::string source = text(p, "source", wp);
  if (source == "dem") d.source = Source::Dem;
  else if (source == "experiment") d.source = Source::Experiment;
  else throw InputError(wp.at("source") + " = \"" + source + "\": must be \"dem\" or \"experiment\"");
  const std::string role = p.contains("role") ? text(p, "role", wp) : "fit";
  if (role == "fit") d.role = Role::Fit;
  else if (role == "verify") d.role = Role::Verify;
  else throw InputError(wp.at("role") + " = \"" + role + "\": must be \"fit\" or \"verify\"");
  if (!p.contains("overrides")) missing(wp, "overrides", "the scenario of the point; {} for the base");
  d.overrides = p.at("overrides");
  d.scenario = apply_overrides(base, d.overrides, wp.at("overrides"));
  if (p.contains("scenario_hash") && text(p, "scenario_hash", wp) != scenario_hash(d.scenario))
    throw InputError(wp.at("scenario_hash") + ": the base scenario and overrides give " +
                     scenario_hash(d.scenario) + ", not the " + text(p, "scenario_hash", wp) +
                     " it was measured with (was the base scenario changed?)");

  if (p.contains("v_c_mm_s")) {
    if (!p.contains("v_c_spread_mm_s")) missing(wp, "v_c_spread_mm_s", "a measured v_c needs its spread");
    d.velocity_m_s = units::mm_to_m(number(p, "v_c_mm_s", wp));
    d.velocity_spread_m_s = units::mm_to_m(number(p, "v_c_spread_mm_s", wp));
    if (d.velocity_spread_m_s < 0.0) throw InputError(wp.at("v_c_spread_mm_s") + ": must be >= 0");
    if (p.contains("periods")) {
      const double n = number(p, "periods", wp);
      if (n < 0 || std::floor(n) != n) throw InputError(wp.at("periods") + ": must be a whole number >= 0");
      d.periods = static_cast<int>(n);
    }
    d.velocity_sigma_m_s = mean_sigma(d.velocity_spread_m_s, d.periods);
  }
  if (p.contains("rate_per_s")) {
    if (d.velocity_m_s) throw InputError(wp.text + ": give v_c_mm_s or rate_per_s, not both");
    if (!p.contains("rate_spread_per_s")) missing(wp, "rate_spread_per_s", "a measured R_c needs its spread");
    const double rate = number(p, "rate_per_s", wp), spread = number(p, "rate_spread_per_s", wp);
    if (!(rate > 0.0)) throw InputError(wp.at("rate_per_s") + ": must be > 0 (R_c is zero unless conveyed)");
    if (spread < 0.0) throw InputError(wp.at("rate_spread_per_s") + ": must be >= 0");
    d.rate_per_s = rate;
    d.velocity_m_s = velocity_for_rate(rate, d.scenario);
    d.velocity_spread_m_s = velocity_for_rate(spread, d.scenario);
    d.velocity_sigma_m_s = d.velocity_spread_m_s;
  }
  if (p.contains("state") && p.contains("states"))
    throw InputError(wp.text + ": give state or states, not both");
  if (p.contains("state")) d.allowed_states.push_back(state_from(p.at("state"), wp, "state"));
  if (p.contains("states")) {
    const auto& list = p.at("states");
    if (!list.is_array() || list.empty() || list.size() > 2)
      throw InputError(wp.at("states") + " = " + list.dump() + ": one or two of 1, 2, 3");
    for (const auto& s : list) d.allowed_states.push_back(state_from(s, wp, "states"));
  }
  if (!d.velocity_m_s && d.allowed_states.empty())
    throw InputError(wp.text + ": observes nothing: give v_c_mm_s, rate_per_s, state or states");
  // A zero spread is allowed: the fit's velocity floor keeps the point's weight finite.
  if (p.contains("weight")) {
    d.weight = number(p, "weight", wp);
    if (!(d.weight >= 0.0)) throw InputError(wp.at("weight") + ": must be >= 0");
  }
  if (p.contains("dem_wall_time_s")) d.dem_wall_time_s = number(p, "dem_wall_time_s", wp);
  if (p.contains("note")) d.note = text(p, "note", wp);
  return d;
}

Scenario base_scenario(const nlohmann::json& j, const std::string& origin) {
  if (j.contains("base_scenario_toml")) {
    if (!j.at("base_scenario_toml").is_string())
      throw InputError(origin + " base_scenario_toml: must be a string");
    return read_scenario_text(j.at("base_scenario_toml").get<std::string>(), origin + " base_scenario_toml");
  }
  if (j.contains("base_scenario")) {
    if (!j.at("base_scenario").is_string()) throw InputError(origin + " base_scenario: must be a string");
    const std::filesystem::path p = j.at("base_scenario").get<std::string>();
    return read_scenario_file((p.is_absolute() ? p : data_file(p)).string());
  }
  return read_scenario_file(default_scenario_path().string());
}

}  // namespace

Dataset parse_dataset(const nlohmann::json& j, const std::string& origin) {
  if (!j.is_object()) throw InputError(origin + ": a dataset is a JSON object");
  static const std::set<std::string> keys = {"format", "version", "name", "description",
                                             "base_scenario", "base_scenario_toml", "points",
                                             "failed", "provenance"};
  for (const auto& [key, value] : j.items())
    if (!keys.count(key)) throw InputError(origin + " " + key + ": unknown field");
  if (!j.contains("format") || j.at("format") != "vibcon-dataset")
    throw InputError(origin + " format: missing or not \"vibcon-dataset\"");
  if (!j.contains("version") || j.at("version") != dataset_format_version)
    throw InputError(origin + " version: missing or not " + std::to_string(dataset_format_version));
  if (!j.contains("points") || !j.at("points").is_array())
    throw InputError(origin + " points: missing (an array of points)");
  Dataset d;
  d.path = origin;
  d.name = j.contains("name") && j.at("name").is_string() ? j.at("name").get<std::string>()
                                                          : std::filesystem::path(origin).stem().string();
  d.base = base_scenario(j, origin);
  std::set<std::string> ids;
  for (size_t i = 0; i < j.at("points").size(); ++i) {
    DataPoint p = parse_point(j.at("points")[i], d.base, Where{origin + " points[" + std::to_string(i) + "]"});
    if (!ids.insert(p.id).second) throw InputError(origin + " points[" + std::to_string(i) + "] id \"" + p.id + "\": used twice");
    d.points.push_back(std::move(p));
  }
  if (j.contains("failed")) {
    for (const auto& f : j.at("failed")) {
      if (!f.is_object() || !f.contains("id") || !f.contains("message"))
        throw InputError(origin + " failed: each entry needs id and message");
      d.failed.push_back({f.at("id").get<std::string>(), f.value("overrides", nlohmann::json::object()),
                          f.at("message").get<std::string>()});
    }
  }
  if (j.contains("provenance")) d.provenance = j.at("provenance");
  d.hash = dataset_content_hash(j);
  return d;
}

std::string dataset_content_hash(const nlohmann::json& j) {
  nlohmann::json content = j;
  content.erase("provenance");
  return text_hash_hex(content.dump());
}

bool dataset_file_holds(const std::string& path, const nlohmann::json& j) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) return false;
  // Anything unreadable or not JSON is simply replaced.
  const nlohmann::json old = nlohmann::json::parse(read_text_file(path), nullptr, false);
  if (old.is_discarded() || !old.is_object()) return false;
  // Everything but the making stamp: the campaign, the cache, the DEM settings and the engine
  // in the provenance must match too.
  auto unstamped = [](nlohmann::json d) {
    if (d.contains("provenance")) d["provenance"] = without_making_stamp(d["provenance"]);
    return d;
  };
  return unstamped(old) == unstamped(j);
}

Dataset read_dataset(const std::string& path) {
  const std::string body = read_text_file(path);
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(body);
  } catch (const nlohmann::json::parse_error& e) {
    throw InputError(path + ": not valid JSON: " + e.what());
  }
  return parse_dataset(j, path);
}

nlohmann::json dataset_to_json(const Dataset& d) {
  nlohmann::json points = nlohmann::json::array();
  for (const DataPoint& p : d.points) {
    nlohmann::json j = {{"id", p.id},
                        {"source", source_name(p.source)},
                        {"role", role_name(p.role)},
                        {"overrides", p.overrides},
                        {"scenario_hash", scenario_hash(p.scenario)},
                        {"weight", p.weight}};
    if (p.rate_per_s) {
      j["rate_per_s"] = *p.rate_per_s;
      j["rate_spread_per_s"] = *p.rate_per_s * p.velocity_spread_m_s / *p.velocity_m_s;
    } else if (p.velocity_m_s) {
      j["v_c_mm_s"] = units::m_to_mm(*p.velocity_m_s);
      j["v_c_spread_mm_s"] = units::m_to_mm(p.velocity_spread_m_s);
      j["periods"] = p.periods;
    }
    if (p.allowed_states.size() == 1) j["state"] = state_number(p.allowed_states[0]);
    if (p.allowed_states.size() > 1) {
      j["states"] = nlohmann::json::array();
      for (FlowState s : p.allowed_states) j["states"].push_back(state_number(s));
    }
    if (p.dem_wall_time_s > 0.0) j["dem_wall_time_s"] = p.dem_wall_time_s;
    if (!p.note.empty()) j["note"] = p.note;
    points.push_back(j);
  }
  nlohmann::json failed = nlohmann::json::array();
  for (const FailedRun& f : d.failed)
    failed.push_back({{"id", f.id}, {"overrides", f.overrides}, {"message", f.message}});
  nlohmann::json j = {{"format", "vibcon-dataset"},
                      {"version", dataset_format_version},
                      {"name", d.name},
                      {"base_scenario_toml", scenario_to_toml(d.base)},
                      {"points", points},
                      {"failed", failed}};
  if (!d.provenance.is_null()) j["provenance"] = d.provenance;
  return j;
}

}  // namespace vibcon::calibrate
