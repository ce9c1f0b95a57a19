// The sweep CSV writer (see sweep_csv.hpp).
#include "cli/sweep_csv.hpp"

#include <iomanip>

#include "core/provenance.hpp"
#include "core/similarity.hpp"
#include "core/text_file.hpp"
#include "core/units.hpp"

namespace vibcon::cli {

void write_sweep_csv(const std::string& path, const std::vector<SweepAxis>& axes,
                     const std::vector<SweepPoint>& points, const std::vector<Prediction>& preds,
                     const Scenario& base, const SweepCsvLabels& labels,
                     const std::optional<CalibratedRange>& range) {
  AtomicFile f(path);
  auto& out = f.stream();
  auto prov = provenance(base, 0);
  prov["model"] = labels.model;
  prov["calibration"] = labels.calibration;
  if (!labels.preset.empty()) prov["preset"] = labels.preset;
  for (const auto& [k, v] : prov.items())
    out << "# " << k << ": " << (v.is_string() ? v.get<std::string>() : v.dump()) << "\n";
  for (const auto& a : axes) out << a.variable << ",";
  out << "gamma,v_c_mm_s,standard_error_mm_s,period_spread_mm_s,flow_state,r_c_per_s,"
         "tips_per_period,steady,periods" << (range ? ",in_calibrated_range" : "") << "\n";
  out << std::setprecision(8);
  for (size_t i = 0; i < points.size(); ++i) {
    for (double v : points[i].values) out << v << ",";
    const Prediction& p = preds[i];
    out << p.vibration_strength << "," << units::m_to_mm(p.conveying_velocity_m_s) << ","
        << units::m_to_mm(p.standard_error_m_s) << "," << units::m_to_mm(p.period_spread_m_s)
        << "," << state_number(p.state) << "," << p.conveying_rate_per_s << ","
        << p.tips_crossed_per_period << "," << (p.steady ? 1 : 0) << "," << p.periods_simulated;
    if (range) out << "," << (outside_range_by_similarity(*range, points[i].scenario).empty() ? 1 : 0);
    out << "\n";
  }
  f.commit();
}

}  // namespace vibcon::cli
