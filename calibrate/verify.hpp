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
#include "calibrate/dem_correction.hpp"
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
  // The model's own uncertainty of its v_c: a DEM correction's standard deviation, 0 for a
  // model that gives none. Then how many of it, with the DEM's standard error in quadrature,
  // the error is: |error| / sqrt(model_sd^2 + dem_se^2).
  double model_sd_m_s = 0.0;
  double error_in_sd = 0.0;
};

struct VerifySummary {
  std::string model;
  std::string calibration;  // file used, or "defaults"
  std::vector<VerifyRow> rows;
  std::vector<std::string> left_out;  // "id: why" for points a DEM correction could not judge
  size_t left_out_trained = 0;        // of those, the ones it was trained on (the rest: outside its box)
  double median_abs_error_m_s = 0.0, worst_abs_error_m_s = 0.0;
  double within_goal_rate = 0.0, within_noise_rate = 0.0, state_agreement_rate = 0.0;
  double median_model_time_s = 0.0, median_time_ratio = 0.0;  // DEM / model
  // Shares of the rows with a model_sd whose error is within 1 and within 2 of error_in_sd's
  // units (NaN when no row has one): about 68 % and 95 % for an honest normal uncertainty.
  double within_1_sd_rate = 0.0, within_2_sd_rate = 0.0;
};

// |error| <= max(0.2 |v_DEM|, 0.5 mm/s): the goal of issue-level verification.
bool within_goal(double model_m_s, double dem_m_s);

// One row's judgement: error, goal, noise band and states (the DEM's given state, or its
// v_c's). Times are left 0.
VerifyRow judge_point(const std::string& id, double gamma, double dem_m_s, double dem_spread_m_s,
                      double dem_standard_error_m_s, double model_m_s, FlowState dem_state);

// Points with a DEM velocity, in dataset order: role verify (or every one when `all`).
std::vector<DataPoint> held_out_points(const Dataset& d, bool all);

VerifySummary verify_model(const Model& model, const ParameterValues& params, const std::string& calibration,
                           const std::vector<DataPoint>& points, const PredictOptions& options);

// A model with its DEM correction against the points the correction was not trained on (by
// dataset name and point id; datasets gives each point's) and that lie in its box; the others
// are listed in left_out. The model runs with the correction's parameters; the time is the
// model's and the correction's together.
VerifySummary verify_corrected(const Model& model, const DemCorrection& correction, const std::string& label,
                               const std::vector<DataPoint>& points, const std::vector<std::string>& datasets,
                               const PredictOptions& options);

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
