// What a fit is worth: the Jacobian of the weighted residuals by central differences, the
// covariance of the fitted parameters s^2 (J^T J)^-1 with s^2 = SSR / (n - p) (J of weighted
// residuals, so this is the s^2 (J^T W J)^-1 of the unweighted ones), their standard errors and
// correlations, R^2 of v_c, and the leave-one-out error of every velocity point by the
// linearised PRESS formula e_i / (1 - h_ii), h the diagonal of the hat matrix J (J^T J)^-1 J^T.
// A parameter the data do not determine (the one dominating the flattest direction of a
// singular J^T J, dropped until the rest is well conditioned) gets no standard error and is
// named; the others keep theirs, computed over the identified subset.
#pragma once
#include <string>
#include <vector>

#include <Eigen/Dense>

#include "calibrate/fit.hpp"

namespace vibcon::calibrate {

struct ParameterEstimate {
  std::string name, unit;
  double value;
  double standard_error;  // NaN when not identifiable
  double lower, upper;
  bool at_bound;          // within 1e-3 of the box in unit coordinates
};

struct PointRow {
  std::string id;
  Source source;
  bool has_velocity;
  double observed_m_s, sigma_m_s, model_m_s;
  double loo_error_m_s;   // NaN when not available
  bool has_state;
  std::vector<FlowState> allowed;
  FlowState model_state;
  bool state_ok;
};

struct FitReport {
  std::vector<ParameterEstimate> estimates;
  Eigen::MatrixXd correlation;
  std::vector<std::string> unidentifiable;
  std::vector<PointRow> rows;
  int velocity_residuals = 0, state_residuals = 0;
  double residual_variance = 0.0;  // s^2
  double r_squared = 0.0;          // weighted, over the velocity points
  double rms_error_m_s = 0.0;      // unweighted, over the velocity points
  double loo_rms_error_m_s = 0.0;
  int states_agreeing = 0;
};

FitReport analyse_fit(const FitProblem& problem, const FitResult& result, const FitSettings& settings);

}  // namespace vibcon::calibrate
