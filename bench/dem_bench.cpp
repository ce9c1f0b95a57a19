// DEM benchmark on the paper's scene: 1500 settled particles, A = 0.4 mm, f = 40 Hz, 5 deg.
// Prints particle-steps per second on 1 and 2 threads, the wall time per simulated second
// and where the time goes. Usage: dem_bench [settled.bin] [steps]; without a settled state it
// pours and settles the heap first (a few minutes). Thread counts to run may follow the step
// count (default: 1 2).
#include <omp.h>

#include <cstdio>
#include <ctime>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <vector>

#include "core/scenario.hpp"
#include "dem/checkpoint.hpp"
#include "dem/preparation.hpp"
#include "dem/probes.hpp"
#include "dem/run.hpp"
#include "dem/system.hpp"
#include "dem/time_step.hpp"

using namespace vibcon;
using namespace vibcon::dem;

namespace {

// CPU time of the whole process: on a busy machine it shows what the run cost, where wall time
// also counts the time it waited for a core.
double process_cpu_s() {
  timespec ts{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

void load_or_settle(DemSystem& sys, const std::string& path, const std::string& hash) {
  if (!path.empty() && std::filesystem::exists(path)) {
    load_checkpoint(path, sys, "settled", hash);
    return;
  }
  std::fprintf(stderr, "settling 1500 particles (no settled state given)...\n");
  const double top = generate_hopper(sys, 1);
  sys.initialise();
  settle(sys, top, {});
  if (!path.empty()) save_checkpoint(path, sys, "settled", hash, "");
}

}  // namespace

int main(int argc, char** argv) {
  const std::string settled = argc > 1 ? argv[1] : "";
  const long steps = argc > 2 ? std::atol(argv[2]) : 20000;
  std::vector<int> thread_counts;
  for (int a = 3; a < argc; ++a) thread_counts.push_back(std::atoi(argv[a]));
  if (thread_counts.empty()) thread_counts = {1, 2};
  const Scenario s = paper_scenario();
  const DemSettings d;
  const double dt = checked_time_step(s, d, 1e-3);
  DemSystem base(s, d, dt);
  // The settled heap of `vibcon dem` on the paper scenario with seed 1 serves here too.
  const std::string hash = preparation_hash(s, d, 1);
  base.set_threads(2);
  try {
    load_or_settle(base, settled, hash);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "%s\n", e.what());
    return 2;
  }
  base.set_drive_active(true);
  base.restart_clock();
  std::printf("DEM benchmark: paper scene, %zu particles, A = 0.4 mm, f = 40 Hz, dt = %.4g s, %ld steps\n",
              base.particles().size(), dt, steps);
  for (int threads : thread_counts) {
    DemSystem sys = base;
    sys.set_threads(threads);
    omp_set_num_threads(threads);
    Probes probes(sys.particles().size(), s.drive.period_s(), 0);
    probes.start(sys);
    // Warm up (first rebuilds, caches), then measure.
    for (int k = 0; k < 500; ++k) sys.step();
    sys.reset_phase_times();
    const auto builds0 = sys.pairs().builds;
    double output = 0.0;
    const double t0 = omp_get_wtime(), cpu0 = process_cpu_s();
    for (long k = 0; k < steps; ++k) {
      sys.step();
      probes.after_step(sys);
      if (k % 3236 == 0) {  // one time-series sample per 0.001 s, as the paper records
        const double o0 = omp_get_wtime();
        volatile double v = probes.sample(sys).v[3];
        (void)v;
        output += omp_get_wtime() - o0;
      }
    }
    const double wall = omp_get_wtime() - t0, cpu = process_cpu_s() - cpu0;
    const PhaseTimes pt = sys.phase_times();
    const double rate = static_cast<double>(steps) * static_cast<double>(sys.particles().size()) / wall;
    std::printf("\n%d thread%s: %.3g particle-steps/s, %.0f steps/s, %.1f s wall per simulated second\n",
                threads, threads > 1 ? "s" : "", rate, steps / wall, wall / (steps * dt));
    std::printf("  cpu time %.3g s for %.3g s wall (%.2f cores busy), %.3g particle-steps per cpu-second\n",
                cpu, wall, cpu / wall,
                static_cast<double>(steps) * static_cast<double>(sys.particles().size()) / cpu);
    std::printf("  contacts %5.1f %%  walls %5.1f %%  neighbour lists %5.1f %% (%llu builds)  "
                "integration %5.1f %%  output %5.1f %%\n",
                100 * pt.contacts / wall, 100 * pt.walls / wall, 100 * pt.neighbours / wall,
                static_cast<unsigned long long>(sys.pairs().builds - builds0), 100 * pt.integration / wall,
                100 * output / wall);
    std::printf("  pairs in list %zu (%.2f per particle)\n", sys.pairs().pair_count(),
                static_cast<double>(sys.pairs().pair_count()) / sys.particles().size());
  }
  return 0;
}
