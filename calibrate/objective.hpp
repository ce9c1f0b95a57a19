// The calibration objective: weighted least squares on v_c plus a penalty for the wrong flow
// state. Every point gives a fixed set of residuals (so the Jacobian has a fixed shape):
//  - a velocity residual when v_c (or R_c) was observed:
//      r = sqrt(w) (v_model - v_obs) / sigma,  sigma^2 = sigma_obs^2 + floor^2,
//    where sigma_obs is the uncertainty of the observed mean (spread / sqrt(periods)) and the
//    floor stands for what no reduced model resolves (it keeps zero-spread points finite);
//  - a state residual when a state (or a set of allowed states) was observed: 0 when the model's
//    state is allowed, else
//      r = sqrt(w P (1 + d / v_scale)),
//    d being how far the model's v_c lies from the nearest allowed state's band (core's
//    stationary threshold splits the bands). A wrong state costs at least P, as much as a
//    sqrt(P)-sigma velocity miss, and more the deeper it is, which gives the search a slope;
//    the cost grows only linearly with d, so where v_c was measured too the velocity residual
//    (quadratic in the miss) stays the main term.
// w is the point's weight times its source's weight (DEM or experiment).
#pragma once
#include <vector>

#include "calibrate/dataset.hpp"
#include "models/model.hpp"

namespace vibcon::calibrate {

struct ObjectiveSettings {
  double velocity_floor_m_s = 0.1e-3;
  double state_penalty = 4.0;              // P
  double state_velocity_scale_m_s = 1e-3;  // v_scale
  double dem_weight = 1.0;
  double experiment_weight = 1.0;
};

void validate(const ObjectiveSettings& s);

enum class ResidualKind { Velocity, State };

struct ResidualSlot {
  int point;  // index into the points
  ResidualKind kind;
};

// The residual layout of these points: velocity then state slot of each point, in point order.
std::vector<ResidualSlot> residual_layout(const std::vector<DataPoint>& points);

// Weight of a point after its source's weight.
double point_weight(const DataPoint& p, const ObjectiveSettings& s);
// sigma of its velocity residual (observed uncertainty and floor in quadrature).
double velocity_sigma(const DataPoint& p, const ObjectiveSettings& s);
// True when the predicted v_c falls in one of the allowed states.
bool state_agrees(const DataPoint& p, double model_v_c_m_s);

// Residuals for one prediction per point, in residual_layout order.
std::vector<double> residuals(const std::vector<DataPoint>& points,
                              const std::vector<Prediction>& predictions,
                              const ObjectiveSettings& s);

}  // namespace vibcon::calibrate
