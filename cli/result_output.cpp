// CSV form of model series (trajectories, layers).
#include "cli/result_output.hpp"

#include <iomanip>

#include "core/provenance.hpp"
#include "core/scenario_io.hpp"
#include "core/text_file.hpp"
#include "core/units.hpp"

namespace vibcon::cli {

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
