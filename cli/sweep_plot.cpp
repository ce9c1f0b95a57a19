// The sweep's gnuplot scripts (see sweep_plot.hpp).
#include "cli/sweep_plot.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "calibrate/dataset.hpp"
#include "core/data_paths.hpp"
#include "core/design_variables.hpp"
#include "core/input_error.hpp"
#include "core/units.hpp"

namespace vibcon::cli {

namespace {

std::string num(double v) {
  char b[64];
  std::snprintf(b, sizeof b, "%.10g", v);
  return b;
}

std::string axis_label(const std::string& var) {
  if (var == "amplitude_mm") return "amplitude A [mm]";
  if (var == "frequency_hz") return "frequency f [Hz]";
  if (var == "incline_deg") return "inclination theta [deg]";
  if (var == "fin_height_mm") return "fin height h_F [mm]";
  if (var == "tan_alpha") return "steep face tan(alpha)";
  if (var == "tan_beta") return "gentle face tan(beta)";
  return var;
}

std::string value_text(const std::string& var, double v) {
  if (var == "amplitude_mm") return "A = " + num(v) + " mm";
  if (var == "frequency_hz") return "f = " + num(v) + " Hz";
  if (var == "incline_deg") return "theta = " + num(v) + " deg";
  if (var == "fin_height_mm") return "h_F = " + num(v) + " mm";
  if (var == "tan_alpha") return "tan alpha = " + num(v);
  if (var == "tan_beta") return "tan beta = " + num(v);
  if (var == "gravity_m_s2") return "g = " + num(v) + " m/s2";
  return var + " = " + num(v);
}

std::string short_num(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%.3g", v);
  return b;
}

bool same_value(double a, double b) { return std::abs(a - b) <= 1e-6 * std::max({1.0, std::abs(a), std::abs(b)}); }

// Half the smallest spacing of an axis: each grid cell is that wide on either side.
double half_gap(const SweepAxis& a) {
  double g = 0.0;
  for (size_t i = 1; i < a.values.size(); ++i) {
    const double d = std::abs(a.values[i] - a.values[i - 1]);
    if (d > 0.0 && (g == 0.0 || d < g)) g = d;
  }
  return 0.5 * g;
}

std::pair<double, double> extent(const SweepAxis& a) {
  const auto [lo, hi] = std::minmax_element(a.values.begin(), a.values.end());
  const double h = half_gap(a);
  return {*lo - h, *hi + h};
}

std::string state_label(const std::vector<FlowState>& states) {
  if (states.size() == 1) return "S" + std::to_string(state_number(states[0]));
  std::string t = "S";
  for (size_t i = 0; i < states.size(); ++i) t += (i ? "/" : "") + std::to_string(state_number(states[i]));
  return t;
}

struct Columns {
  int vc, se, state, rc, steady, in_range;  // 1-based; in_range 0 when the CSV has none
};

Columns columns_of(const SweepPlotInput& in) {
  const int n = static_cast<int>(in.axes.size());
  return {n + 2, n + 3, n + 5, n + 6, n + 8, in.range ? n + 10 : 0};
}

std::string line_script(const SweepPlotInput& in, size_t axis) {
  const Columns c = columns_of(in);
  const int cx = static_cast<int>(axis) + 1;
  const bool rate = in.metric == "R_c";
  const auto [x0, x1] = extent(in.axes[axis]);
  std::string s = "set datafile separator ','\n";
  s += "set title \"" + in.title + "\\n" + fixed_values_text(in.base, {in.axes[axis].variable}) + "\" noenhanced\n";
  s += "set key off\nset grid\nset xrange [" + num(x0) + ":" + num(x1) + "]\n";
  s += "set xlabel '" + axis_label(in.axes[axis].variable) + "' noenhanced\nset ylabel '" +
       std::string(rate ? "R_c [1/s]" : "v_c [mm/s]") + "' noenhanced\nset xzeroaxis lt -1\n";
  if (in.marked_design) {
    const std::string x = num(get_design_variable(*in.marked_design, in.axes[axis].variable));
    s += "set arrow from " + x + ", graph 0 to " + x + ", graph 1 nohead dashtype 2 lw 2 lc rgb 'black'\n";
    s += "set label 'design' at " + x + ", graph 0.95 offset char 0.5,0 tc rgb 'black'\n";
  }
  if (rate)
    s += "plot '" + in.csv_path + "' using " + std::to_string(cx) + ":" + std::to_string(c.rc) + " with linespoints lw 2 pt 7\n";
  else
    s += "plot '" + in.csv_path + "' using " + std::to_string(cx) + ":" + std::to_string(c.vc) + ":" +
         std::to_string(c.se) + " with yerrorlines lw 2 pt 7\n";
  return s;
}

// What is drawn over both maps: the calibrated range as a box, the paper's facts as labelled
// circles, points outside the range crossed; `settings` before the plots, `key_entries` after
// each plot's cells.
struct Overlays {
  std::string settings, key_entries;
};

struct Box {
  double x0, x1, y0, y1;
};

Overlays plane_overlays(const SweepPlotInput& in, const SweepAxis& ax, const SweepAxis& ay, Box view, const std::string& row,
                        const std::string& cx, const std::string& cy, bool third_axis) {
  Overlays o;
  bool box = false;
  if (in.range) {  // where both axes are quantities of the range
    const QuantityRange* rx = find_range(*in.range, ax.variable);
    const QuantityRange* ry = find_range(*in.range, ay.variable);
    box = rx && ry;
    if (box)
      o.settings += "set object 1 rect from " + num(rx->lower) + "," + num(ry->lower) + " to " + num(rx->upper) + "," +
                    num(ry->upper) + " front fillstyle empty border lc rgb 'black' dashtype 2 lw 2\n";
  }
  int label = 0, facts_drawn = 0;
  for (const FactMark& f : in.facts) {
    if (third_axis) break;  // the facts lie in the base's plane only
    if (f.x < view.x0 || f.x > view.x1 || f.y < view.y0 || f.y > view.y1) continue;
    ++facts_drawn;
    o.settings += "set label " + std::to_string(++label) + " \"" + state_label(f.states) + "\" at " + num(f.x) + "," +
                  num(f.y) + " front point pt 6 ps 2 lw 2 lc rgb 'black' offset char 0.8,0.8 tc rgb 'black' font ',10'\n";
  }
  if (in.marked_design && !third_axis) {
    const double x = get_design_variable(*in.marked_design, ax.variable), y = get_design_variable(*in.marked_design, ay.variable);
    o.settings += "set label " + std::to_string(++label) + " '' at " + num(x) + "," + num(y) +
                  " front point pt 3 ps 3 lw 3 lc rgb '#00a000'\n";
    o.key_entries += ", 1/0 with points pt 3 ps 3 lw 3 lc rgb '#00a000' title 'the design'";
  }
  const Columns c = columns_of(in);
  if (c.in_range)
    o.key_entries += ", '' using (" + row + " && $" + std::to_string(c.in_range) + " == 0 ? $" + cx + " : 1/0):" + cy +
                     " with points pt 2 ps 0.8 lc rgb 'black' title 'outside the calibrated range'";
  if (facts_drawn) o.key_entries += ", 1/0 with points pt 6 ps 2 lw 2 lc rgb 'black' title \"the paper's experiment (its state)\"";
  if (box) o.key_entries += ", 1/0 with lines dashtype 2 lw 2 lc rgb 'black' title 'calibrated range'";
  return o;
}

// The pair of maps over axes ix (x) and iy (y); with a third axis iz, only its rows at z_value.
std::string map_script(const SweepPlotInput& in, size_t ix, size_t iy, std::optional<std::pair<size_t, double>> third) {
  const Columns c = columns_of(in);
  const SweepAxis &ax = in.axes[ix], &ay = in.axes[iy];
  const std::string cx = std::to_string(ix + 1), cy = std::to_string(iy + 1);
  // Rows of this map: all, or those at the third axis' value.
  std::string row = "1";
  std::vector<std::string> varying = {ax.variable, ay.variable};
  Scenario shown = in.base;
  std::vector<Prediction> mine;
  if (third) {
    const auto& [iz, z] = *third;
    row = "(abs($" + std::to_string(iz + 1) + " - (" + num(z) + ")) <= 1e-6 * (abs(" + num(z) + ") > 1 ? abs(" + num(z) + ") : 1))";
    set_design_variable(shown, in.axes[iz].variable, z);
  }
  for (size_t i = 0; i < in.points.size(); ++i)
    if (!third || same_value(in.points[i].values[third->first], third->second)) mine.push_back(in.predictions[i]);
  const bool rate = in.metric == "R_c";
  double scale = conveying_scale_mm_s(mine);
  int clipped = 0;
  double rate_max = 0.0;
  for (const Prediction& p : mine) {
    clipped += std::abs(units::m_to_mm(p.conveying_velocity_m_s)) > scale * (1.0 + 1e-12);
    rate_max = std::max(rate_max, p.conveying_rate_per_s);
  }
  if (rate) scale = rate_max > 0.0 ? rate_max : 1.0;
  const auto [x0, x1] = extent(ax);
  const auto [y0, y1] = extent(ay);
  const std::string hx = num(half_gap(ax)), hy = num(half_gap(ay));

  std::string s = "set datafile separator ','\n";
  s += "set multiplot layout 1,2 title \"" + in.title + "\\n" + fixed_values_text(shown, varying) + "\" noenhanced\n";
  s += "set grid front\nset xrange [" + num(x0) + ":" + num(x1) + "]\nset yrange [" + num(y0) + ":" + num(y1) + "]\n";
  s += "set xlabel '" + axis_label(ax.variable) + "' noenhanced\nset ylabel '" + axis_label(ay.variable) + "' noenhanced\n";
  s += "set style fill solid 1.0 noborder\nset key below left Left reverse noenhanced\n";
  const Overlays over = plane_overlays(in, ax, ay, {x0, x1, y0, y1}, row, cx, cy, third.has_value());
  s += over.settings;
  const std::string cells = "'" + in.csv_path + "' using (" + row + " ? $" + cx + " : 1/0):" + cy + ":(" + hx + "):(" + hy + "):";
  const std::string& extras = over.key_entries;

  // Left: the flow state, four flat colours.
  s += "set title 'flow state' noenhanced\n";
  s += "set palette defined (0.5 '#d9d9d9', 1.5 '#d9d9d9', 1.5 '#4393c3', 2.5 '#4393c3', 2.5 '#d6604d', 3.5 '#d6604d', "
       "3.5 '#000000', 4.5 '#000000')\n";
  s += "set cbrange [0.5:4.5]\nset cbtics ('State 1' 1, 'State 2' 2, 'State 3' 3, 'not converged' 4)\n";
  s += "plot " + cells + "($" + std::to_string(c.steady) + " == 1 ? $" + std::to_string(c.state) +
       " : 4) with boxxyerror lc palette notitle" + extras + "\n";
  // Right: v_c (or R_c), its colour scale the conveying range.
  s += "unset cbtics\nset cbtics autofreq\n";
  if (rate) {
    s += "set title 'R_c [1/s]' noenhanced\nset palette defined (0 'white', 1 '#b2182b')\n";
    s += "set cbrange [0:" + num(scale) + "]\n";
    s += "plot " + cells + "($" + std::to_string(c.rc) + ") with boxxyerror lc palette notitle" + extras + "\n";
  } else {
    s += "set title \"v_c [mm/s], colour clipped at +-" + short_num(scale) + " (the fastest steady State 3" +
         (clipped ? "; " + std::to_string(clipped) + " points beyond it" : "") + ")\" noenhanced\n";
    s += "set palette defined (-1 '#2166ac', 0 'white', 1 '#b2182b')\n";
    s += "set cbrange [-" + num(scale) + ":" + num(scale) + "]\n";
    s += "clip(v) = v > " + num(scale) + " ? " + num(scale) + " : (v < -" + num(scale) + " ? -" + num(scale) + " : v)\n";
    s += "plot " + cells + "(clip($" + std::to_string(c.vc) + ")) with boxxyerror lc palette notitle" + extras + "\n";
  }
  s += "unset multiplot\n";
  return s;
}

}  // namespace

double conveying_scale_mm_s(const std::vector<Prediction>& predictions) {
  double conveying = 0.0, any = 0.0;
  for (const Prediction& p : predictions) {
    const double v = units::m_to_mm(p.conveying_velocity_m_s);
    if (p.steady && p.state == FlowState::Conveyed) conveying = std::max(conveying, v);
    any = std::max(any, std::abs(v));
  }
  if (conveying > 0.0) return conveying;
  return any > 0.0 ? any : 1.0;
}

std::string fixed_values_text(const Scenario& s, const std::vector<std::string>& varying) {
  std::string t;
  for (const std::string& var : design_variable_names()) {
    if (std::find(varying.begin(), varying.end(), var) != varying.end()) continue;
    if (is_fin_variable(var) && s.trough.fins.is_smooth()) continue;
    t += (t.empty() ? "" : ", ") + value_text(var, get_design_variable(s, var));
  }
  if (s.trough.fins.is_smooth()) t += (t.empty() ? "" : ", ") + std::string("smooth floor");
  return t;
}

std::vector<FactMark> facts_in_plane(const Scenario& base, const std::string& x_var, const std::string& y_var) {
  const calibrate::Dataset facts = calibrate::read_dataset(data_file("datasets/paper-facts.json").string());
  std::vector<FactMark> marks;
  for (const calibrate::DataPoint& f : facts.points) {
    if (f.source != calibrate::Source::Experiment || f.allowed_states.empty()) continue;
    if (f.scenario.trough.fins.is_smooth() != base.trough.fins.is_smooth()) continue;
    bool in_plane = true;
    for (const std::string& var : design_variable_names()) {
      if (var == x_var || var == y_var || (is_fin_variable(var) && base.trough.fins.is_smooth())) continue;
      in_plane = in_plane && same_value(get_design_variable(f.scenario, var), get_design_variable(base, var));
    }
    if (in_plane) marks.push_back({get_design_variable(f.scenario, x_var), get_design_variable(f.scenario, y_var), f.allowed_states});
  }
  return marks;
}

std::vector<PlannedPlot> plan_sweep_plots(const SweepPlotInput& in, std::string& why_none) {
  std::vector<size_t> varying;
  for (size_t a = 0; a < in.axes.size(); ++a)
    if (in.axes[a].values.size() > 1) varying.push_back(a);
  if (varying.empty()) {
    why_none = "no plot: no axis varies";
    return {};
  }
  if (varying.size() > 3) {
    why_none = "no plot: " + std::to_string(varying.size()) + " axes vary (a plot takes 1, 2, or 3 as one map pair per value of the third)";
    return {};
  }
  if (varying.size() == 1) return {{"", line_script(in, varying[0])}};
  if (varying.size() == 2) return {{"", map_script(in, varying[0], varying[1], std::nullopt), 1500, 640}};
  std::vector<PlannedPlot> plots;
  const SweepAxis& third = in.axes[varying[2]];
  for (double z : third.values)
    plots.push_back({"-" + third.variable + "-" + num(z), map_script(in, varying[0], varying[1], std::make_pair(varying[2], z)), 1500, 640});
  return plots;
}

}  // namespace vibcon::cli
