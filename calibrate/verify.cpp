// Model against held-out DEM points, one at a time so each prediction is timed on its own.
#include "calibrate/verify.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>

#include "core/input_error.hpp"
#include "core/metrics.hpp"
#include "core/units.hpp"

namespace vibcon::calibrate {

bool within_goal(double model_m_s, double dem_m_s) {
  return std::abs(model_m_s - dem_m_s) <= std::max(0.2 * std::abs(dem_m_s), 0.5e-3);
}

std::vector<DataPoint> held_out_points(const Dataset& d, bool all) {
  std::vector<DataPoint> out;
  for (const DataPoint& p : d.points)
    if (p.source == Source::Dem && p.velocity_m_s && (all || p.role == Role::Verify)) out.push_back(p);
  return out;
}

namespace {
double median(std::vector<double> v) {
  if (v.empty()) return std::nan("");
  std::sort(v.begin(), v.end());
  const size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}
}  // namespace

VerifySummary verify_model(const Model& model, const ParameterValues& params, const std::string& calibration,
                           const std::vector<DataPoint>& points, const PredictOptions& options) {
  std::vector<VerifyRow> rows;
  for (const DataPoint& p : points) {
    const auto t0 = std::chrono::steady_clock::now();
    const Prediction pred = model.predict(p.scenario, params, options);
    const double t = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    VerifyRow r;
    r.id = p.id;
    r.gamma = vibration_strength(p.scenario);
    r.dem_m_s = *p.velocity_m_s;
    r.dem_spread_m_s = p.velocity_spread_m_s;
    r.dem_standard_error_m_s = mean_sigma(p.velocity_spread_m_s, p.periods);
    r.model_m_s = pred.conveying_velocity_m_s;
    r.error_m_s = r.model_m_s - r.dem_m_s;
    r.within_goal = within_goal(r.model_m_s, r.dem_m_s);
    r.within_noise = std::abs(r.error_m_s) <= 2.0 * r.dem_standard_error_m_s;
    r.dem_state = p.allowed_states.empty() ? classify_flow(r.dem_m_s) : p.allowed_states.front();
    r.model_state = classify_flow(r.model_m_s);
    r.state_ok = r.dem_state == r.model_state;
    r.dem_time_s = p.dem_wall_time_s;
    r.model_time_s = t;
    rows.push_back(r);
  }
  return summarize_rows(model.name(), calibration, std::move(rows));
}

VerifySummary summarize_rows(const std::string& model, const std::string& calibration, std::vector<VerifyRow> rows) {
  VerifySummary s;
  s.model = model;
  s.calibration = calibration;
  std::vector<double> errors, times, ratios;
  int within = 0, noise = 0, agree = 0;
  for (const VerifyRow& r : rows) {
    errors.push_back(std::abs(r.error_m_s));
    times.push_back(r.model_time_s);
    if (r.dem_time_s > 0.0 && r.model_time_s > 0.0) ratios.push_back(r.dem_time_s / r.model_time_s);
    within += r.within_goal;
    noise += r.within_noise;
    agree += r.state_ok;
  }
  const double n = static_cast<double>(rows.size());
  s.rows = std::move(rows);
  s.median_abs_error_m_s = median(errors);
  s.worst_abs_error_m_s = errors.empty() ? std::nan("") : *std::max_element(errors.begin(), errors.end());
  s.within_goal_rate = n > 0 ? within / n : std::nan("");
  s.within_noise_rate = n > 0 ? noise / n : std::nan("");
  s.state_agreement_rate = n > 0 ? agree / n : std::nan("");
  s.median_model_time_s = median(times);
  s.median_time_ratio = median(ratios);
  return s;
}

void check_gamma_band_edges(const std::vector<double>& edges) {
  for (size_t i = 0; i < edges.size(); ++i)
    if (!std::isfinite(edges[i]) || edges[i] <= 0.0 || (i > 0 && edges[i] <= edges[i - 1]))
      throw InputError("--gamma-bands: edges must be finite, > 0 and increasing (got " +
                       std::to_string(edges[i]) + " at position " + std::to_string(i + 1) + ")");
}

std::vector<GammaBand> by_gamma(const VerifySummary& s, const std::vector<double>& edges) {
  check_gamma_band_edges(edges);
  std::vector<GammaBand> bands;
  for (size_t i = 0; i <= edges.size(); ++i) {
    const double lo = i == 0 ? 0.0 : edges[i - 1];
    const double hi = i == edges.size() ? INFINITY : edges[i];
    std::vector<VerifyRow> rows;
    for (const VerifyRow& r : s.rows)
      if (r.gamma >= lo && r.gamma < hi) rows.push_back(r);
    if (!rows.empty()) bands.push_back({lo, hi, summarize_rows(s.model, s.calibration, std::move(rows))});
  }
  return bands;
}

}  // namespace vibcon::calibrate
