// The result of one DEM run, whichever engine ran it: one type, written to result.json by one
// writer and read back by one reader (campaigns, run manifests, the CLI). It is the file's
// type, so its velocities are the file's mm/s, exactly as written (a manifest compares them
// bit for bit); a reader converts them to SI with core/units.
#pragma once
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/metrics.hpp"

namespace vibcon::dem {

inline constexpr const char* embedded_engine_name = "embedded";
inline constexpr const char* liggghts_engine_name = "liggghts";
inline constexpr const char* result_file = "result.json";  // inside a run's folder

// What only a LIGGGHTS run has.
struct LiggghtsRunFacts {
  int mpi_ranks = 1;
  double memory_per_rank_mb = 0.0;
  bool settled_here = false;  // this run settled its own bed (else it started from one)
  nlohmann::json plan;        // the deck's plan (steps, dumps, hopper)
};

struct DemResult {
  std::string engine = embedded_engine_name;
  std::string engine_version;  // the engine's own (vibcon's, or LIGGGHTS' banner)

  // Measurement: per-period v_c and its statistics over the periods after the transient.
  std::vector<double> period_conveying_velocity_mm_s;
  std::size_t transient_periods_skipped = 0;
  std::size_t measured_periods = 0;
  double conveying_velocity_mm_s = 0.0, conveying_velocity_stddev_mm_s = 0.0;
  double conveying_velocity_min_mm_s = 0.0, conveying_velocity_max_mm_s = 0.0;
  std::optional<FlowState> flow_state;  // none with too few measured periods

  double vibration_strength = 0.0;  // Gamma
  double vibrated_time_s = 0.0;
  std::size_t particles_initial = 0, particles_final = 0, discharged_particles = 0;
  double discharged_mass_kg = 0.0;
  std::uint64_t steps = 0;
  double time_step_s = 0.0, rayleigh_time_step_s = 0.0;
  double wall_time_s = 0.0;  // the vibration's, settling excluded
  double particle_steps_per_s = 0.0;
  int threads = 1;
  double bond_number = 0.0;

  std::string settled_from;  // the settled state the vibration started from
  double settle_time_s = 0.0, settle_kinetic_energy_ratio = 0.0;
  std::optional<double> repose_angle_deg;    // a heap's, when this run measured it
  std::optional<double> settle_wall_time_s;  // when this run settled its own bed

  // The inputs as the engine saw them, and the provenance (version, scenario name, seed).
  nlohmann::json dem_settings = nlohmann::json::object(), scenario = nlohmann::json::object(),
                 provenance = nlohmann::json::object();
  std::optional<LiggghtsRunFacts> liggghts;

  // Fills the measurement from the per-period v_c [m/s] (skipping `transient` periods).
  void measure(const std::vector<double>& period_vc_m_s, int transient);
};

nlohmann::json to_json(const DemResult& r);
// std::runtime_error naming `where` and the key for a missing or mistyped field. Keys written
// after a result's first version (engine, bond number, settling times) take their defaults.
DemResult dem_result_from_json(const nlohmann::json& j, const std::string& where);

// <dir>/result.json, written atomically (its presence marks a finished run), and read back.
void write_dem_result(const std::filesystem::path& dir, const DemResult& r);
DemResult read_dem_result(const std::filesystem::path& dir);

}  // namespace vibcon::dem
