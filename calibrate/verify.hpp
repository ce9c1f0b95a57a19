// Verification: calibrated models against DEM points they were not fitted to. Per point the
// DEM v_c and spread, the model's v_c, the error, whether the states agree, and both times;
// per model the median and worst |error|, the share within the goal (20 % or 0.5 mm/s,
// whichever is larger), the share within the DEM's own noise (2 standard errors of its mean),
// the state agreement rate and the DEM/model time ratio; the same summary by bands of Gamma,
// because a reduced model's error grows where the DEM's bed is thrown.
#pragma once
#include <string>
#include <vector>

#include "calibrate/dataset.hpp"
#include "models/model.hpp"

namespace vibcon::calibrate {

struct VerifyRow {
  std::string id;
  double gamma;  // vibration strength of the point
  double dem_m_s, dem_spread_m_s;
  double dem_standard_error_m_s;  // of the DEM's mean: spread / sqrt(periods)
  double model_m_s;
  double error_m_s;   // model - DEM
  bool within_goal;
  bool within_noise;  // |error| <= 2 DEM standard errors
  FlowState dem_state, model_state;
  bool state_ok;
  double dem_time_s, model_time_s;
};

struct VerifySummary {
  std::string model;
  std::string calibration;  // file used, or "defaults"
  std::vector<VerifyRow> rows;
  double median_abs_error_m_s = 0.0, worst_abs_error_m_s = 0.0;
  double within_goal_rate = 0.0, within_noise_rate = 0.0, state_agreement_rate = 0.0;
  double median_model_time_s = 0.0, median_time_ratio = 0.0;  // DEM / model
};

// |error| <= max(0.2 |v_DEM|, 0.5 mm/s): the goal of issue-level verification.
bool within_goal(double model_m_s, double dem_m_s);

// Points with a DEM velocity, in dataset order: role verify (or every one when `all`).
std::vector<DataPoint> held_out_points(const Dataset& d, bool all);

VerifySummary verify_model(const Model& model, const ParameterValues& params, const std::string& calibration,
                           const std::vector<DataPoint>& points, const PredictOptions& options);

// The summary statistics of these rows (NaN rates and medians for none).
VerifySummary summarize_rows(const std::string& model, const std::string& calibration, std::vector<VerifyRow> rows);

struct GammaBand {
  double lower, upper;  // lower <= Gamma < upper (upper infinite for the last band)
  VerifySummary summary;
};
// InputError unless the band edges are finite, positive and increasing.
void check_gamma_band_edges(const std::vector<double>& edges);
// Bands [0, e1), [e1, e2), ..., [ek, inf) of the summary's rows; bands without a point are left
// out. The edges are checked as above.
std::vector<GammaBand> by_gamma(const VerifySummary& s, const std::vector<double>& edges);

}  // namespace vibcon::calibrate
