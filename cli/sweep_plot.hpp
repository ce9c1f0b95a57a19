// The sweep's plots as gnuplot scripts: a line of the metric for one varying axis; for two, a
// state map (States 1-3 and "not converged" in four colours, points outside the calibrated
// range crossed) beside a v_c map whose colour scale is the conveying range, clipped, with the
// clipping in its legend; the paper's experimental states and the calibrated range drawn where
// they fall in the plane; the fixed design values in every title. Three varying axes give one
// such pair per value of the third.
#pragma once
#include <optional>
#include <string>
#include <vector>

#include "core/calibrated_range.hpp"
#include "core/metrics.hpp"
#include "models/model.hpp"
#include "models/sweep.hpp"

namespace vibcon::cli {

// A fact of the paper's experiment in the sweep's plane: its coordinates and the states it allows.
struct FactMark {
  double x = 0.0, y = 0.0;
  std::vector<FlowState> states;
};

struct SweepPlotInput {
  std::vector<SweepAxis> axes;
  std::vector<SweepPoint> points;
  std::vector<Prediction> predictions;
  Scenario base;
  std::string csv_path;
  std::string metric = "v_c";  // or "R_c"
  std::string title;           // model and scenario
  std::optional<CalibratedRange> range;
  std::vector<FactMark> facts;  // for the first two varying axes, in their units
  // A design to show in the plane (a star on the maps, a dashed line on a line plot): the one
  // `vibcon report` is about.
  std::optional<Scenario> marked_design;
};

struct PlannedPlot {
  std::string suffix;  // appended to the plot prefix ("" or "-incline_deg-5")
  std::string script;  // the body for render_plot
  int width_px = 900, height_px = 640;
};

// The plots for this sweep; none (with the reason in why_none) for no varying axis or more than three.
std::vector<PlannedPlot> plan_sweep_plots(const SweepPlotInput& in, std::string& why_none);

// The colour scale of a v_c map: the fastest steady State-3 v_c (the conveying range); the
// largest |v_c| when nothing conveys; 1 mm/s when everything is zero.
double conveying_scale_mm_s(const std::vector<Prediction>& predictions);

// "theta = 5 deg, tan alpha = 2, ..." for the design variables that do not vary.
std::string fixed_values_text(const Scenario& s, const std::vector<std::string>& varying);

// The experiment's facts (data/datasets/paper-facts.json) that lie in the plane of varying
// axes x_var, y_var through the base: same fixed design values and floor kind.
std::vector<FactMark> facts_in_plane(const Scenario& base, const std::string& x_var, const std::string& y_var);

}  // namespace vibcon::cli
