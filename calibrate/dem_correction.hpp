// The DEM correction of a reduced model: a Gaussian process, trained on DEM points, from a
// point's design quantities and the model's own v_c there to the DEM's v_c. The model is the
// cheap fidelity and the DEM the dear one; its v_c enters as one more input (a two-fidelity
// regression), so the correction can bend the model's answer where the DEM does, not only
// shift it. It answers only inside the box of its training points, with the model parameters
// it was trained with, and says how sure it is (the process's standard deviation).
//
// File format (JSON, "format": "vibcon-dem-correction", "version": 1): docs/calibration-and-verification.md, "DEM correction".
#pragma once
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "calibrate/dataset.hpp"
#include "calibrate/gaussian_process.hpp"
#include "core/calibrated_range.hpp"
#include "models/model.hpp"

namespace vibcon::calibrate {

inline constexpr int dem_correction_format_version = 1;

// amplitude_mm, frequency_hz, incline_deg, bed_depth_mm, tan_alpha, tan_beta, fin_height_mm:
// the inputs besides the model's v_c, each scaled to [0, 1] over the training box.
const std::vector<std::string>& correction_quantities();

struct CorrectionPoint {
  std::string id;
  std::string dataset;             // name of the dataset it came from (the cross-validation's fold)
  // Trained at several gravities, a point counts as its similar image at the range's
  // image_gravity_m_s2: its quantities and velocities are the image's (velocities times
  // sqrt(g_image / g)), and gravity_m_s2 records the point's own.
  std::vector<double> quantities;  // in correction_quantities() order, edge units
  double gamma;                    // vibration strength, for the reports
  double model_m_s, dem_m_s, dem_standard_error_m_s;
  double gravity_m_s2 = 9.8;       // the DEM run's own
};

struct DemCorrection {
  std::string model;
  std::string model_calibration;     // label of the calibration it ran the model with
  ParameterValues model_parameters;  // resolved: the values it ran the model with
  CalibratedRange range;             // the training points' box, gravity and floor kind too
  double velocity_scale_m_s = 1.0;   // spread of the training DEM v_c: targets are v_c / it
  std::vector<CorrectionPoint> training;
  GaussianProcess gp;
};

struct CorrectedVelocity {
  double v_c_m_s;
  double standard_deviation_m_s;  // of the corrected v_c, from the process
  FlowState state;                // of v_c itself
  // The states at v_c - 2 sd and v_c + 2 sd: equal when the state is settled by the
  // correction, apart when its error band spans a threshold (then `state` is only a guess).
  FlowState state_low, state_high;
  bool state_settled() const { return state_low == state_high; }
};

// The correction at a scenario where the model gave model_m_s; InputError naming the
// quantities outside the training box. Trained at one gravity, it answers at another through
// the similarity law (core/similarity.hpp): for the similar scenario at its training gravity,
// the velocities scaled by sqrt(g_train / g) into it and back.
CorrectedVelocity corrected_velocity(const DemCorrection& c, const Scenario& s, double model_m_s);
// The quantities of s outside the box, judged as corrected_velocity judges them (empty: inside).
std::vector<std::string> outside_correction_box(const DemCorrection& c, const Scenario& s);

// Trains on points whose model v_c is already known (model_m_s, one per point). InputError for
// fewer than 10 points, a smooth floor, or a point without a DEM v_c.
DemCorrection train_dem_correction(const std::string& model, const std::string& model_calibration,
                                   const ParameterValues& model_parameters, const std::vector<DataPoint>& points,
                                   const std::vector<std::string>& datasets, const std::vector<double>& model_m_s,
                                   const GpFitSettings& settings);

// Leave one dataset out: for each dataset, a correction trained (hyperparameters and all) on
// the others predicts its points. Rows of the corrected and of the plain model, per point.
struct CrossValidationRow {
  std::string id, dataset;
  double gamma, dem_m_s, dem_standard_error_m_s, model_m_s, corrected_m_s, corrected_sd_m_s;
};
std::vector<CrossValidationRow> cross_validate(const DemCorrection& c, const GpFitSettings& settings);

nlohmann::json dem_correction_to_json(const DemCorrection& c);
// InputError naming the path and the field for a malformed file or one of another model.
DemCorrection read_dem_correction(const std::string& path, const Model& model);
// data/calibrations/<model>-dem-correction.json
std::string shipped_dem_correction_path(const std::string& model_name);

}  // namespace vibcon::calibrate
