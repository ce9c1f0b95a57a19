// Training, applying, cross-validating, writing and reading a model's DEM correction.
#include "calibrate/dem_correction.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <set>

#include "calibrate/calibration_file.hpp"
#include "core/data_paths.hpp"
#include "core/input_error.hpp"
#include "core/metrics.hpp"
#include "core/similarity.hpp"
#include "core/text_file.hpp"
#include "core/units.hpp"
#include "models/registry.hpp"

namespace vibcon::calibrate {

namespace {

constexpr int minimum_training_points = 10;
const char* format_name = "vibcon-dem-correction";

// Each quantity scaled to [0, 1] over the training box (a quantity the training never varied
// is 0 everywhere), the model's v_c by the training DEM's spread.
Eigen::VectorXd scaled_inputs(const CalibratedRange& range, double velocity_scale_m_s,
                              const std::vector<double>& quantities, double model_m_s) {
  const auto& names = correction_quantities();
  Eigen::VectorXd x(static_cast<Eigen::Index>(names.size() + 1));
  for (size_t k = 0; k < names.size(); ++k) {
    const QuantityRange* q = find_range(range, names[k]);
    const double span = q ? q->upper - q->lower : 0.0;
    x[static_cast<Eigen::Index>(k)] = span > 0.0 ? (quantities[k] - q->lower) / span : 0.0;
  }
  x[static_cast<Eigen::Index>(names.size())] = model_m_s / velocity_scale_m_s;
  return x;
}

GpTrainingData training_data(const CalibratedRange& range, double scale, const std::vector<CorrectionPoint>& points) {
  const auto n = static_cast<Eigen::Index>(points.size());
  GpTrainingData d;
  d.inputs.resize(n, static_cast<Eigen::Index>(correction_quantities().size() + 1));
  d.targets.resize(n);
  d.noise_sd.resize(n);
  for (Eigen::Index i = 0; i < n; ++i) {
    const CorrectionPoint& p = points[static_cast<size_t>(i)];
    d.inputs.row(i) = scaled_inputs(range, scale, p.quantities, p.model_m_s).transpose();
    d.targets[i] = p.dem_m_s / scale;
    d.noise_sd[i] = p.dem_standard_error_m_s / scale;
  }
  return d;
}

double spread_of(const std::vector<CorrectionPoint>& points) {
  double mean = 0.0, var = 0.0;
  for (const auto& p : points) mean += p.dem_m_s;
  mean /= static_cast<double>(points.size());
  for (const auto& p : points) var += (p.dem_m_s - mean) * (p.dem_m_s - mean);
  return std::sqrt(var / static_cast<double>(points.size()));
}

CalibratedRange range_of(const std::vector<CorrectionPoint>& points, const CalibratedRange& whole) {
  // The box of these points, with the gravity and floor kind of the whole training set.
  CalibratedRange r = whole;
  const auto& names = correction_quantities();
  for (QuantityRange& q : r.ranges) {
    const auto it = std::find(names.begin(), names.end(), q.name);
    if (it == names.end()) continue;
    const size_t k = static_cast<size_t>(it - names.begin());
    q.lower = q.upper = points.front().quantities[k];
    for (const auto& p : points) {
      q.lower = std::min(q.lower, p.quantities[k]);
      q.upper = std::max(q.upper, p.quantities[k]);
    }
  }
  return r;
}

DemCorrection trained_on(const std::string& model, const std::string& calibration, const ParameterValues& params,
                         std::vector<CorrectionPoint> points, const CalibratedRange& range, const GpFitSettings& settings) {
  const double scale = spread_of(points);
  if (!(scale > 0.0)) throw InputError("DEM correction: the training points' DEM v_c do not vary");
  GpTrainingData data = training_data(range, scale, points);
  GpHyperparameters h = fit_gp_hyperparameters(data, settings);
  return DemCorrection{model, calibration, params, range, scale, std::move(points),
                       GaussianProcess(std::move(data), std::move(h))};
}

std::string where_in(const std::string& path, const std::string& field) { return path + ": " + field; }

const nlohmann::json& need(const nlohmann::json& j, const std::string& key, const std::string& path) {
  if (!j.is_object() || !j.contains(key)) throw InputError(where_in(path, key) + ": missing");
  return j.at(key);
}

double need_number(const nlohmann::json& j, const std::string& key, const std::string& path) {
  const nlohmann::json& v = need(j, key, path);
  if (!v.is_number() || !std::isfinite(v.get<double>())) throw InputError(where_in(path, key) + ": must be a finite number");
  return v.get<double>();
}

}  // namespace

const std::vector<std::string>& correction_quantities() {
  static const std::vector<std::string> names = {"amplitude_mm", "frequency_hz", "incline_deg", "bed_depth_mm",
                                                 "tan_alpha",    "tan_beta",     "fin_height_mm"};
  return names;
}

std::vector<std::string> outside_correction_box(const DemCorrection& c, const Scenario& s) {
  return outside_range_by_similarity(c.range, s);
}

CorrectedVelocity corrected_velocity(const DemCorrection& c, const Scenario& s, double model_m_s) {
  const auto outside = outside_correction_box(c, s);
  if (!outside.empty()) {
    std::string text = "the DEM correction answers only inside the box of its training points:";
    for (const auto& line : outside) text += " " + line + ";";
    throw InputError(text);
  }
  // Trained at one gravity, it answers at another for the similar scenario (the model obeys the
  // law exactly, the DEM within its noise), the velocities scaled into it and back.
  const auto image = similar_image_for_range(c.range, s);
  const Scenario& asked = image ? image->scenario : s;
  const double k = image ? image->velocity_factor : 1.0;
  std::vector<double> quantities;
  for (const auto& name : correction_quantities()) quantities.push_back(calibrated_quantity(asked, name));
  const Eigen::VectorXd x = scaled_inputs(c.range, c.velocity_scale_m_s, quantities, model_m_s * k);
  const double v = c.gp.mean(x) * c.velocity_scale_m_s / k;
  const double sd = c.gp.standard_deviation(x) * c.velocity_scale_m_s / k;
  return {v, sd, classify_flow(v), classify_flow(v - 2.0 * sd), classify_flow(v + 2.0 * sd)};
}

DemCorrection train_dem_correction(const std::string& model, const std::string& model_calibration,
                                   const ParameterValues& model_parameters, const std::vector<DataPoint>& points,
                                   const std::vector<std::string>& datasets, const std::vector<double>& model_m_s,
                                   const GpFitSettings& settings) {
  if (points.size() != datasets.size() || points.size() != model_m_s.size())
    throw InputError("DEM correction: one dataset name and one model v_c per point are needed");
  if (points.size() < static_cast<size_t>(minimum_training_points))
    throw InputError("DEM correction: " + std::to_string(points.size()) + " DEM points with a v_c; at least " +
                     std::to_string(minimum_training_points) + " are needed");
  std::vector<Scenario> scenarios;
  std::set<std::pair<std::string, std::string>> ids;  // (dataset, id): ids repeat across datasets
  for (size_t i = 0; i < points.size(); ++i) {
    const DataPoint& p = points[i];
    if (p.source != Source::Dem || !p.velocity_m_s)
      throw InputError("DEM correction: point " + p.id + " has no DEM v_c");
    if (p.scenario.trough.fins.is_smooth())
      throw InputError("DEM correction: point " + p.id + " has a smooth floor; the correction is for finned troughs");
    if (!ids.insert({datasets[i], p.id}).second)
      throw InputError("DEM correction: point " + p.id + " appears twice in dataset " + datasets[i]);
    scenarios.push_back(p.scenario);
  }
  const CalibratedRange range = calibrated_range_of(scenarios);
  std::vector<CorrectionPoint> training;
  for (size_t i = 0; i < points.size(); ++i) {
    const DataPoint& p = points[i];
    const auto image = similar_image_for_range(range, p.scenario);
    const Scenario& counted = image ? image->scenario : p.scenario;
    const double k = image ? image->velocity_factor : 1.0;
    CorrectionPoint c{p.id, datasets[i], {}, vibration_strength(counted), model_m_s[i] * k, *p.velocity_m_s * k,
                      mean_sigma(p.velocity_spread_m_s, p.periods) * k, p.scenario.gravity()};
    for (const auto& name : correction_quantities()) c.quantities.push_back(calibrated_quantity(counted, name));
    training.push_back(std::move(c));
  }
  return trained_on(model, model_calibration, model_parameters, std::move(training), range, settings);
}

std::vector<CrossValidationRow> cross_validate(const DemCorrection& c, const GpFitSettings& settings) {
  std::vector<std::string> folds;
  for (const auto& p : c.training)
    if (std::find(folds.begin(), folds.end(), p.dataset) == folds.end()) folds.push_back(p.dataset);
  if (folds.size() < 2) throw InputError("DEM correction: cross-validation needs points from two datasets or more");
  std::vector<CrossValidationRow> rows;
  for (const std::string& fold : folds) {
    std::vector<CorrectionPoint> rest;
    for (const auto& p : c.training)
      if (p.dataset != fold) rest.push_back(p);
    if (rest.size() < static_cast<size_t>(minimum_training_points)) continue;
    // The fold's points are judged with the rest's box for scaling; the process itself says
    // little outside it, which the cross-validation should show, not hide.
    const DemCorrection part =
        trained_on(c.model, c.model_calibration, c.model_parameters, rest, range_of(rest, c.range), settings);
    for (const auto& p : c.training) {
      if (p.dataset != fold) continue;
      const Eigen::VectorXd x = scaled_inputs(part.range, part.velocity_scale_m_s, p.quantities, p.model_m_s);
      rows.push_back({p.id, p.dataset, p.gamma, p.dem_m_s, p.dem_standard_error_m_s, p.model_m_s,
                      part.gp.mean(x) * part.velocity_scale_m_s, part.gp.standard_deviation(x) * part.velocity_scale_m_s});
    }
  }
  return rows;
}

nlohmann::json dem_correction_to_json(const DemCorrection& c) {
  const auto& names = correction_quantities();
  const GpHyperparameters& h = c.gp.hyperparameters();
  nlohmann::json lengths = nlohmann::json::object();
  for (size_t k = 0; k < names.size(); ++k) lengths[names[k]] = h.length_scales[k];
  lengths["model_v_c"] = h.length_scales[names.size()];
  nlohmann::json training = nlohmann::json::array();
  for (const auto& p : c.training) {
    nlohmann::json q = nlohmann::json::object();
    for (size_t k = 0; k < names.size(); ++k) q[names[k]] = p.quantities[k];
    training.push_back({{"id", p.id}, {"dataset", p.dataset}, {"quantities", q}, {"gamma", p.gamma},
                        {"model_v_c_mm_s", units::m_to_mm(p.model_m_s)}, {"dem_v_c_mm_s", units::m_to_mm(p.dem_m_s)},
                        {"dem_standard_error_mm_s", units::m_to_mm(p.dem_standard_error_m_s)},
                        {"gravity_m_s2", p.gravity_m_s2}});
  }
  return {{"format", format_name},
          {"version", dem_correction_format_version},
          {"model", c.model},
          {"model_calibration", c.model_calibration},
          {"model_parameters", parameters_to_json(find_model(c.model), c.model_parameters)},
          {"calibrated_range", calibrated_range_to_json(c.range)},
          {"velocity_scale_mm_s", units::m_to_mm(c.velocity_scale_m_s)},
          {"hyperparameters",
           {{"length_scales", lengths}, {"signal_sd", h.signal_sd}, {"nugget_sd", h.nugget_sd},
            {"units", "inputs scaled to [0, 1] over the calibrated range, the model's v_c and the targets by velocity_scale_mm_s"}}},
          {"training", training}};
}

DemCorrection read_dem_correction(const std::string& path, const Model& model) {
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(read_text_file(path));
  } catch (const nlohmann::json::exception& e) {
    throw InputError(path + ": not valid JSON (" + std::string(e.what()) + ")");
  }
  if (need(j, "format", path) != format_name) throw InputError(where_in(path, "format") + ": must be \"" + format_name + "\"");
  if (need(j, "version", path) != dem_correction_format_version)
    throw InputError(where_in(path, "version") + ": must be " + std::to_string(dem_correction_format_version));
  const nlohmann::json& m = need(j, "model", path);
  if (!m.is_string() || m.get<std::string>() != model.name())
    throw InputError(where_in(path, "model") + ": is " + m.dump() + ", not " + model.name());
  const ParameterValues given = parameters_from_json(model, need(j, "model_parameters", path), where_in(path, "model_parameters"));
  const ParameterValues params = resolve_parameters(model, given);
  const CalibratedRange range = calibrated_range_from_json(need(j, "calibrated_range", path), path);
  const double scale = units::mm_to_m(need_number(j, "velocity_scale_mm_s", path));
  if (!(scale > 0.0)) throw InputError(where_in(path, "velocity_scale_mm_s") + ": must be > 0");
  const auto& names = correction_quantities();
  const nlohmann::json& hj = need(j, "hyperparameters", path);
  const nlohmann::json& lj = need(hj, "length_scales", path + " hyperparameters");
  GpHyperparameters h;
  for (const auto& name : names) h.length_scales.push_back(need_number(lj, name, path + " hyperparameters.length_scales"));
  h.length_scales.push_back(need_number(lj, "model_v_c", path + " hyperparameters.length_scales"));
  for (double l : h.length_scales)
    if (!(l > 0.0)) throw InputError(where_in(path, "hyperparameters.length_scales") + ": every one must be > 0");
  h.signal_sd = need_number(hj, "signal_sd", path + " hyperparameters");
  h.nugget_sd = need_number(hj, "nugget_sd", path + " hyperparameters");
  if (!(h.signal_sd > 0.0) || h.nugget_sd < 0.0)
    throw InputError(where_in(path, "hyperparameters") + ": signal_sd must be > 0 and nugget_sd >= 0");
  std::vector<CorrectionPoint> training;
  const nlohmann::json& tj = need(j, "training", path);
  if (!tj.is_array() || tj.size() < static_cast<size_t>(minimum_training_points))
    throw InputError(where_in(path, "training") + ": must list at least " + std::to_string(minimum_training_points) + " points");
  for (const auto& t : tj) {
    const std::string where = path + " training point";
    const nlohmann::json& id = need(t, "id", where);
    const nlohmann::json& ds = need(t, "dataset", where);
    if (!id.is_string() || !ds.is_string()) throw InputError(where + ": id and dataset must be text");
    CorrectionPoint p{id.get<std::string>(), ds.get<std::string>(), {}, need_number(t, "gamma", where + " " + id.get<std::string>()),
                      units::mm_to_m(need_number(t, "model_v_c_mm_s", where)), units::mm_to_m(need_number(t, "dem_v_c_mm_s", where)),
                      units::mm_to_m(need_number(t, "dem_standard_error_mm_s", where))};
    if (p.dem_standard_error_m_s < 0.0) throw InputError(where + " " + p.id + ": dem_standard_error_mm_s must be >= 0");
    // Written since the correction learnt from several gravities; before, every point was the range's one.
    const QuantityRange* g = find_range(range, "gravity_m_s2");
    p.gravity_m_s2 = t.contains("gravity_m_s2") ? need_number(t, "gravity_m_s2", where + " " + p.id) : g ? g->lower : 9.8;
    if (!(p.gravity_m_s2 > 0.0)) throw InputError(where + " " + p.id + ": gravity_m_s2 must be > 0");
    const nlohmann::json& q = need(t, "quantities", where + " " + p.id);
    for (const auto& name : names) p.quantities.push_back(need_number(q, name, where + " " + p.id + " quantities"));
    training.push_back(std::move(p));
  }
  GpTrainingData data = training_data(range, scale, training);
  const nlohmann::json& label = need(j, "model_calibration", path);
  if (!label.is_string()) throw InputError(where_in(path, "model_calibration") + ": must be text");
  return DemCorrection{model.name(), label.get<std::string>(), params, range, scale, std::move(training),
                       GaussianProcess(std::move(data), std::move(h))};
}

std::string shipped_dem_correction_path(const std::string& model_name) {
  return (data_directory() / "calibrations" / (model_name + "-dem-correction.json")).string();
}

}  // namespace vibcon::calibrate
