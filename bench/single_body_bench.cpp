// Wall time of the single-body model: one prediction at the paper's point (A = 0.4 mm,
// f = 40 Hz, theta = 5 deg) and the Table 1 No. 3 grid (10 amplitudes x 15 frequencies) on 1
// and 2 threads. Run: build/bench/bench_single_body
#include <omp.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <vector>

#include "core/design_variables.hpp"
#include "core/scenario_io.hpp"
#include "models/single_body.hpp"
#include "models/sweep.hpp"

using namespace vibcon;

namespace {
double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}
}  // namespace

int main() {
  const SingleBodyModel model;
  const ParameterValues params = resolve_parameters(model, {});
  Scenario paper = paper_scenario();

  std::vector<double> times;
  Prediction p;
  for (int i = 0; i < 200; ++i) {
    const auto t0 = std::chrono::steady_clock::now();
    p = model.predict(paper, params, PredictOptions{});
    times.push_back(seconds_since(t0));
  }
  std::sort(times.begin(), times.end());
  std::printf("single-body predict at A = 0.4 mm, f = 40 Hz, theta = 5 deg: median %.3f ms, "
              "min %.3f ms (v_c = %.4f mm/s, state %d, %d periods)\n",
              1e3 * times[times.size() / 2], 1e3 * times.front(), p.conveying_velocity_m_s * 1e3,
              state_number(p.state), p.periods_simulated);

  std::vector<SweepAxis> axes = {{"amplitude_mm", parse_axis_values("A", "0.1:1.0:0.1")},
                                 {"frequency_hz", parse_axis_values("f", "10:80:5")}};
  const auto points = expand_grid(paper, axes);
  PredictOptions sweep_options;
  sweep_options.max_periods = 300;  // as `vibcon sweep` does by default
  for (int threads : {1, 2}) {
    if (threads > omp_get_num_procs()) break;
    double best = 1e30;
    for (int rep = 0; rep < 3; ++rep) {
      const auto t0 = std::chrono::steady_clock::now();
      run_sweep(model, params, points, sweep_options, threads);
      best = std::min(best, seconds_since(t0));
    }
    std::printf("Table 1 No. 3 grid (%zu points) on %d thread%s: %.3f s (best of 3, %.2f ms a "
                "point a thread)\n",
                points.size(), threads, threads > 1 ? "s" : "", best,
                1e3 * best * threads / static_cast<double>(points.size()));
  }
  return 0;
}
