// Wall time of every registered reduced model at the paper's DEM point (A = 0.4 mm, f = 40 Hz,
// theta = 5 deg) and over the Table 1 No. 2 sweep (A = 0.6 mm, f = 10-80 Hz step 5), one
// point at a time on one thread, with default options. Target: under 10 ms a point.
// Run: build/bench/bench_models [repeats]
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>

#include "core/units.hpp"
#include "models/registry.hpp"

using namespace vibcon;

namespace {

// Best of `repeats` wall times, in ms, and the prediction of the last run.
double time_ms(const Model& m, const Scenario& s, int repeats, Prediction& out) {
  double best = 1e300;
  for (int r = 0; r < repeats; ++r) {
    const auto t0 = std::chrono::steady_clock::now();
    out = m.predict(s, {}, PredictOptions{});
    best = std::min(best, std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count());
  }
  return best;
}

}  // namespace

int main(int argc, char** argv) {
  const int repeats = argc > 1 ? std::max(1, std::atoi(argv[1])) : 3;
  std::printf("paper point A = 0.4 mm, f = 40 Hz, theta = 5 deg (best of %d)\n", repeats);
  std::printf("  %-12s %10s %12s %8s\n", "model", "ms", "v_c [mm/s]", "periods");
  for (const auto& m : all_models()) {
    Prediction p;
    const double ms = time_ms(*m, paper_scenario(), repeats, p);
    std::printf("  %-12s %10.2f %+12.4f %8d\n", m->name().c_str(), ms,
                units::m_to_mm(p.conveying_velocity_m_s), p.periods_simulated);
  }
  std::printf("\nTable 1 No. 2: A = 0.6 mm, f = 10-80 Hz step 5, theta = 5 deg\n");
  std::printf("  %-12s %10s %10s %10s %14s\n", "model", "total ms", "mean ms", "max ms", "not periodic");
  for (const auto& m : all_models()) {
    double total = 0.0, worst = 0.0;
    int open = 0, n = 0;
    for (double f = 10.0; f <= 80.0 + 1e-9; f += 5.0, ++n) {
      Scenario s = paper_scenario();
      s.drive = drive_at(s, 0.6e-3, f);
      Prediction p;
      const double ms = time_ms(*m, s, 1, p);
      total += ms;
      worst = std::max(worst, ms);
      if (!p.steady || p.steady_period_multiple == 0) ++open;
    }
    std::printf("  %-12s %10.1f %10.2f %10.2f %10d/%d\n", m->name().c_str(), total, total / n, worst,
                open, n);
  }
  return 0;
}
