// The report's inputs besides the predictions (see report_inputs.hpp).
#include "cli/report_inputs.hpp"

#include <cmath>
#include <cstdio>

#include "calibrate/default_predictor.hpp"
#include "cli/dem_snapshot_plot.hpp"
#include "core/design_variables.hpp"
#include "core/input_error.hpp"
#include "core/json_difference.hpp"
#include "core/scenario_io.hpp"

namespace vibcon::cli {

namespace fs = std::filesystem;

namespace {

// The dotted names of the leaves of a JSON difference ("drive.amplitude_mm").
void list_differences(const nlohmann::json& diff, const std::string& prefix, std::vector<std::string>& out) {
  for (const auto& [k, v] : diff.items()) {
    if (v.is_object() && !v.empty()) list_differences(v, prefix + k + ".", out);
    else out.push_back(prefix + k);
  }
}

}  // namespace

std::string formatted(const char* format, double v) {
  char b[64];
  std::snprintf(b, sizeof b, format, v);
  return b;
}

SweepAxis axis_through(const Scenario& s, const std::string& var, double span, int n, int& left_out) {
  const double x = get_design_variable(s, var);
  const double half = var == "incline_deg" ? 10.0 * span : span * std::abs(x);
  SweepAxis a{var, {}};
  for (int k = 0; k < n; ++k) {
    const double v = x - half + 2.0 * half * k / (n - 1);
    Scenario probe = s;
    try {
      set_design_variable(probe, var, v);
      a.values.push_back(v);
    } catch (const InputError&) {
      ++left_out;
    }
  }
  return a;
}

DemCheck read_dem_check(const std::string& dir, const Scenario& s) {
  DemCheck c;
  c.dir = dir;
  std::error_code ec;
  if (!fs::exists(c.dir / dem::result_file, ec))
    throw InputError("--dem " + dir + ": no " + dem::result_file + " there (give the output folder of a finished vibcon dem run)");
  try {
    c.result = dem::read_dem_result(c.dir);
  } catch (const std::runtime_error& e) {
    throw InputError(std::string("--dem ") + dir + ": " + e.what());
  }
  nlohmann::json diff = difference_from(c.result.scenario, scenario_to_json(s));
  diff.erase("name");
  std::vector<std::string> fields, design_fields;
  list_differences(diff, "", fields);
  for (const auto& f : fields) {
    const bool design = f.rfind("drive.", 0) == 0 || f.rfind("fins.", 0) == 0 || f.rfind("environment.", 0) == 0 ||
                        f == "trough.incline_deg";
    (design ? design_fields : c.other_fields).push_back(f);
  }
  if (!design_fields.empty()) {
    std::string list;
    for (const auto& f : design_fields) list += (list.empty() ? "" : ", ") + f;
    throw InputError("--dem " + dir + ": the run is of another design (it differs in " + list +
                     "); give the design's options as the run had them");
  }
  c.snapshots = particle_snapshots(c.dir);
  return c;
}

ErrorBand error_band(const ModelOptions& o, const Model& model, const ModelChoice& choice, double gamma) {
  ErrorBand b;
  const nlohmann::json& record = calibrate::shipped_verification_record();
  const nlohmann::json* entry = nullptr;
  for (const auto& m : record.at("models"))
    if (m.value("model", std::string()) == model.name()) entry = &m;
  if (!entry) {
    b.why_not = "the shipped verification record holds no line for the " + model.name() + " model";
    return b;
  }
  const std::string verified_as = entry->value("calibration", std::string());
  const bool same = o.params.empty() && (verified_as == choice.calibration ||
                                         (verified_as.rfind("model defaults", 0) == 0 && choice.calibration == "model defaults"));
  if (!same) {
    b.why_not = "the record verified the " + model.name() + " model with " + verified_as + ", not with the parameters used here (" +
                choice.calibration + (o.params.empty() ? "" : " and --param") + ")";
    return b;
  }
  b.applies = true;
  b.calibration = verified_as;
  b.rows = entry->value("rows", nlohmann::json::array());
  const nlohmann::json* chosen = entry;
  b.gamma_text = "all Gamma";
  static const nlohmann::json no_bands = nlohmann::json::array();
  const nlohmann::json& bands = entry->contains("gamma_bands") ? entry->at("gamma_bands") : no_bands;
  for (const auto& band : bands) {
    const double lo = band.value("gamma_lower", 0.0);
    const double hi = band.contains("gamma_upper") && band.at("gamma_upper").is_number() ? band.at("gamma_upper").get<double>() : INFINITY;
    if (gamma >= lo && gamma < hi && band.value("points", 0) > 0) {
      chosen = &band;
      b.gamma_text = std::isinf(hi) ? "Gamma >= " + formatted("%g", lo) : "Gamma " + formatted("%g", lo) + "-" + formatted("%g", hi);
    }
  }
  b.median_mm_s = chosen->value("median_abs_error_mm_s", 0.0);
  b.worst_mm_s = chosen->value("worst_abs_error_mm_s", 0.0);
  b.state_agreement = chosen->value("state_agreement_rate", 0.0);
  b.points = chosen->value("points", 0);
  return b;
}

}  // namespace vibcon::cli
