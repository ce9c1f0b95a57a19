// JSON and CSV forms of model results.
#include "cli/result_output.hpp"

#include <iomanip>

#include "core/provenance.hpp"
#include "core/scenario_io.hpp"
#include "core/text_file.hpp"
#include "core/units.hpp"

namespace vibcon::cli {

nlohmann::json prediction_to_json(const Prediction& p) {
  return {{"model", p.model},
          {"conveying_velocity_mm_s", units::m_to_mm(p.conveying_velocity_m_s)},
          {"period_spread_mm_s", units::m_to_mm(p.period_spread_m_s)},
          {"standard_error_mm_s", units::m_to_mm(p.standard_error_m_s)},
          {"flow_state", state_number(p.state)},
          {"flow_state_description", state_description(p.state)},
          {"conveying_rate_per_s", p.conveying_rate_per_s},
          {"vibration_strength", p.vibration_strength},
          {"tips_crossed_per_period", p.tips_crossed_per_period},
          {"stick_fraction", p.stick_fraction},
          {"periods_simulated", p.periods_simulated},
          {"steady", p.steady},
          {"steady_period_multiple", p.steady_period_multiple},
          {"confined", p.confined},
          {"extra", p.extra}};
}

void write_series_csv(const std::string& path, const Series& series, const Scenario& s) {
  AtomicFile f(path);
  auto& out = f.stream();
  const auto prov = provenance(s, 0);
  for (const auto& [k, v] : prov.items())
    out << "# " << k << ": " << (v.is_string() ? v.get<std::string>() : v.dump()) << "\n";
  for (size_t i = 0; i < series.columns.size(); ++i) out << (i ? "," : "") << series.columns[i];
  out << "\n" << std::setprecision(10);
  for (const auto& row : series.rows) {
    for (size_t i = 0; i < row.size(); ++i) out << (i ? "," : "") << row[i];
    out << "\n";
  }
  f.commit();
}

}  // namespace vibcon::cli
