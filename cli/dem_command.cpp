// `vibcon dem`: the embedded DEM of the scenario's trough: settle a heap (or a periodic bed),
// vibrate it, write the time series, result JSON, VTK snapshots and checkpoints; or, with
// --engine liggghts, the same scenario as a LIGGGHTS case (cli/dem_liggghts.cpp).
#include <cstdio>
#include <memory>
#include <optional>

#include "cli/commands.hpp"
#include "cli/dem_liggghts.hpp"
#include "cli/scenario_options.hpp"
#include "core/input_error.hpp"
#include "core/units.hpp"
#include "dem/run.hpp"
#include "dem/settings.hpp"

namespace vibcon::cli {

namespace {

struct DemOptionsCli {
  ScenarioOptions scenario;
  EngineOptions engine;
  dem::RunOptions run;
  dem::DemSettings settings;
  std::string rolling_model = "relative_spin";
  std::optional<int> particles;
  std::optional<double> diameter_min_mm, diameter_max_mm, cover_height_mm;
  bool discharge_open = false;
  double hopper_radius_mm = 1.0, hopper_height_mm = 20.0, hopper_center_x_mm = 0.0;
  double periodic_width_mm = 1.0;
};

void run(DemOptionsCli& o) {
  Scenario s = build_scenario(o.scenario);
  if (o.particles) {
    if (*o.particles < 1) throw_bad_field("--particles", *o.particles, "must be >= 1");
    s.bed.particle_count = *o.particles;
  }
  if (o.diameter_min_mm) s.bed.diameter_min_m = units::mm_to_m(*o.diameter_min_mm);
  if (o.diameter_max_mm) s.bed.diameter_max_m = units::mm_to_m(*o.diameter_max_mm);
  if (o.cover_height_mm) s.trough.cover_height_m = units::mm_to_m(*o.cover_height_mm);
  if (o.discharge_open) s.trough.discharge_open = true;
  dem::DemSettings& d = o.settings;
  d.rolling_model = dem::rolling_model_from_name(o.rolling_model);
  d.hopper_radius_m = units::mm_to_m(o.hopper_radius_mm);
  d.hopper_max_height_m = units::mm_to_m(o.hopper_height_mm);
  d.hopper_center_x_m = units::mm_to_m(o.hopper_center_x_mm);
  d.periodic_width_m = units::mm_to_m(o.periodic_width_mm);

  validate(o.engine);
  const nlohmann::json r =
      o.engine.engine == "liggghts" ? run_liggghts_engine(s, d, o.run, o.engine) : dem::run_dem(s, d, o.run);
  if (o.run.quiet || r.is_null()) return;
  std::printf("vibcon dem: scenario %s, A = %.4g mm, f = %.4g Hz, %d particles, %.4g s vibrated\n",
              s.name.c_str(), units::m_to_mm(s.drive.amplitude_m()), s.drive.frequency_hz(),
              r["particles_initial"].get<int>(), r["vibrated_time_s"].get<double>());
  std::printf("  v_c    %+.4f mm/s (period spread %.4f mm/s over %zu periods)\n",
              r["conveying_velocity_mm_s"].get<double>(),
              r["conveying_velocity_stddev_mm_s"].get<double>(),
              r["measured_periods"].get<std::size_t>());
  std::printf("  state  %d (%s)\n", r["flow_state"].get<int>(),
              r["flow_state_description"].get<std::string>().c_str());
  if (r.contains("repose_angle_deg"))
    std::printf("  heap   angle of repose %.1f deg\n", r["repose_angle_deg"].get<double>());
  std::printf("  run    %llu steps of %.3g s, %.1f s wall, %.3g particle-steps/s\n",
              static_cast<unsigned long long>(r["steps"].get<std::uint64_t>()),
              r["time_step_s"].get<double>(), r["wall_time_s"].get<double>(),
              r["particle_steps_per_s"].get<double>());
  std::printf("  output %s/\n", o.run.output_dir.c_str());
}

}  // namespace

void register_dem_command(CLI::App& app) {
  auto o = std::make_shared<DemOptionsCli>();
  CLI::App* cmd = app.add_subcommand("dem", "Run the embedded DEM of the trough: settle a heap, vibrate it, measure v_c");
  add_scenario_options(*cmd, o->scenario);
  add_engine_options(*cmd, o->engine);
  auto* g = "Run";
  cmd->add_option("-o,--output-dir", o->run.output_dir, "Directory for the results (created)")->required()->group(g);
  cmd->add_option("--duration-s", o->run.duration_s, "Vibration time [s], > 0")->capture_default_str()->group(g);
  cmd->add_option("--output-interval-s", o->run.output_interval_s, "Time-series interval [s], > 0")->capture_default_str()->group(g);
  cmd->add_option("--vtk-interval-s", o->run.vtk_interval_s, "VTK snapshot interval [s], 0: none")->capture_default_str()->group(g);
  cmd->add_option("--checkpoint-interval-s", o->run.checkpoint_interval_s, "Checkpoint interval [s], 0: only at the end")->capture_default_str()->group(g);
  cmd->add_option("--threads", o->run.threads, "OpenMP threads, in [1, 256]")->capture_default_str()->group(g);
  cmd->add_option("--seed", o->run.seed, "Seed of the particle generation")->capture_default_str()->group(g);
  cmd->add_flag("--resume", o->run.resume, "Continue the run in --output-dir from its last checkpoint")->group(g);
  cmd->add_option("--settled", o->run.settled_path, "Start vibrating from this settled state: settled.bin of an earlier run (--engine liggghts: the settled/ folder of an earlier case)")->group(g);
  cmd->add_flag("-q,--quiet", o->run.quiet, "No progress bar and no summary")->group(g);

  auto* b = "Bed and trough";
  cmd->add_option("--particles", o->particles, "Particle count, >= 1 (default: the scenario's bed.particle_count)")->group(b);
  cmd->add_option("--diameter-min-mm", o->diameter_min_mm, "Smallest diameter of a uniform size distribution [mm]")->group(b);
  cmd->add_option("--diameter-max-mm", o->diameter_max_mm, "Largest diameter of a uniform size distribution [mm]")->group(b);
  cmd->add_option("--cover-height-mm", o->cover_height_mm, "Cover plate height above the valley floor [mm], 0: none")->group(b);
  cmd->add_flag("--discharge-open", o->discharge_open, "Open +x end: particles leaving it are removed and counted")->group(b);

  auto* n = "DEM numerics and preparation";
  dem::DemSettings& d = o->settings;
  cmd->add_option("--rayleigh-fraction", d.rayleigh_fraction, "Time step as a fraction of the Rayleigh step, eq. (10), in (0, 1)")->capture_default_str()->group(n);
  cmd->add_option("--time-step-s", d.time_step_s, "Time step [s]; overrides --rayleigh-fraction when > 0")->group(n);
  cmd->add_option("--min-steps-per-contact", d.min_steps_per_contact, "Refuse a step unless a Hertz contact at the expected impact speed spans this many")->capture_default_str()->group(n);
  cmd->add_option("--skin-fraction", d.skin_fraction, "Verlet skin / largest diameter, in (0, 2)")->capture_default_str()->group(n);
  cmd->add_option("--max-overlap-fraction", d.max_overlap_fraction, "Blow-up limit: overlap / radius, in (0, 1)")->capture_default_str()->group(n);
  cmd->add_option("--rolling-model", o->rolling_model, "relative_spin or own_spin (EDEM constant directional torque)")->capture_default_str()->group(n);
  cmd->add_option("--hopper-radius-mm", o->hopper_radius_mm, "Hopper radius [mm]")->capture_default_str()->group(n);
  cmd->add_option("--hopper-height-mm", o->hopper_height_mm, "Largest hopper height [mm]")->capture_default_str()->group(n);
  cmd->add_option("--hopper-center-x-mm", o->hopper_center_x_mm, "Hopper axis position along the trough [mm]")->capture_default_str()->group(n);
  cmd->add_option("--settle-ke-ratio", d.settle_ke_ratio, "Settled when mean kinetic energy per particle < this * m g d")->capture_default_str()->group(n);
  cmd->add_option("--settle-max-time-s", d.settle_max_time_s, "Give up settling after this time [s]")->capture_default_str()->group(n);
  cmd->add_flag("--periodic", d.periodic, "Periodic cell (x over whole fin pitches, y over --periodic-width-mm) with a uniform bed of --bed-depth-mm")->group(n);
  cmd->add_option("--periodic-pitches", d.periodic_pitches, "Fin pitches in the periodic cell, >= 1")->capture_default_str()->group(n);
  cmd->add_option("--periodic-width-mm", o->periodic_width_mm, "Width of the periodic cell [mm]")->capture_default_str()->group(n);
  cmd->add_option("--transient-periods", d.transient_periods, "Drive periods left out of the v_c statistics, >= 0")->capture_default_str()->group(n);
  cmd->add_option("--drive-ramp-periods", d.drive_ramp_periods, "Soft start: the amplitude rises linearly from 0 over this many periods, >= 0 (0: full amplitude at t = 0)")->capture_default_str()->group(n);
  cmd->callback([o] { run(*o); });
}

}  // namespace vibcon::cli
