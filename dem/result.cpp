// The DEM result's one writer and one reader.
#include "dem/result.hpp"

#include <stdexcept>

#include "core/json_fields.hpp"
#include "core/text_file.hpp"
#include "dem/period_stats.hpp"

namespace vibcon::dem {

namespace fs = std::filesystem;

void DemResult::measure(const std::vector<double>& period_vc_m_s, int transient) {
  const PeriodStats st = period_stats(period_vc_m_s, transient);
  period_conveying_velocity_mm_s.clear();
  for (double v : period_vc_m_s) period_conveying_velocity_mm_s.push_back(v * 1e3);
  transient_periods_skipped = period_vc_m_s.size() - st.periods;
  measured_periods = st.periods;
  conveying_velocity_mm_s = st.mean_m_s * 1e3;
  conveying_velocity_stddev_mm_s = st.stddev_m_s * 1e3;
  conveying_velocity_min_mm_s = st.min_m_s * 1e3;
  conveying_velocity_max_mm_s = st.max_m_s * 1e3;
  flow_state = measured_flow_state(st.mean_m_s, st.periods);
}

nlohmann::json to_json(const DemResult& r) {
  nlohmann::json j = {
      {"engine", r.engine},
      {"engine_version", r.engine_version},
      {"conveying_velocity_mm_s", r.conveying_velocity_mm_s},
      {"conveying_velocity_stddev_mm_s", r.conveying_velocity_stddev_mm_s},
      {"conveying_velocity_min_mm_s", r.conveying_velocity_min_mm_s},
      {"conveying_velocity_max_mm_s", r.conveying_velocity_max_mm_s},
      {"measured_periods", r.measured_periods},
      {"transient_periods_skipped", r.transient_periods_skipped},
      {"period_conveying_velocity_mm_s", r.period_conveying_velocity_mm_s},
      {"flow_state", r.flow_state ? nlohmann::json(state_number(*r.flow_state)) : nlohmann::json(nullptr)},
      {"flow_state_description", measured_state_description(r.flow_state, r.measured_periods)},
      {"vibration_strength", r.vibration_strength},
      {"vibrated_time_s", r.vibrated_time_s},
      {"particles_initial", r.particles_initial},
      {"particles_final", r.particles_final},
      {"discharged_particles", r.discharged_particles},
      {"discharged_mass_kg", r.discharged_mass_kg},
      {"steps", r.steps},
      {"time_step_s", r.time_step_s},
      {"rayleigh_time_step_s", r.rayleigh_time_step_s},
      {"wall_time_s", r.wall_time_s},
      {"particle_steps_per_s", r.particle_steps_per_s},
      {"threads", r.threads},
      {"bond_number", r.bond_number},
      {"settled_from", r.settled_from},
      {"settle_time_s", r.settle_time_s},
      {"settle_kinetic_energy_ratio", r.settle_kinetic_energy_ratio},
      {"dem_settings", r.dem_settings},
      {"scenario", r.scenario},
      {"provenance", r.provenance},
  };
  // The provenance names the engine as the result does (readers of older files look there).
  j["provenance"]["engine"] = r.engine;
  if (r.liggghts) j["provenance"]["engine_version"] = r.engine_version;
  if (r.repose_angle_deg) j["repose_angle_deg"] = *r.repose_angle_deg;
  if (r.settle_wall_time_s) j["settle_wall_time_s"] = *r.settle_wall_time_s;
  if (r.liggghts) {
    j["mpi_ranks"] = r.liggghts->mpi_ranks;
    j["memory_per_rank_mb"] = r.liggghts->memory_per_rank_mb;
    j["settled_here"] = r.liggghts->settled_here;
    j["liggghts_plan"] = r.liggghts->plan;
  }
  return j;
}

DemResult dem_result_from_json(const nlohmann::json& j, const std::string& where) {
  if (!j.is_object()) throw std::runtime_error(where + ": a DEM result must be a JSON object");
  const JsonFields f{j, where, "DEM result"};
  DemResult r;
  const nlohmann::json& prov = f.at("provenance");
  // Results written before the engine was a key of their own name it in their provenance.
  r.engine = f.get_or<std::string>("engine", prov.value("engine", std::string(embedded_engine_name)));
  r.engine_version = f.get_or<std::string>("engine_version", prov.value("version", std::string()));
  r.period_conveying_velocity_mm_s = f.get<std::vector<double>>("period_conveying_velocity_mm_s");
  r.transient_periods_skipped = f.get<std::size_t>("transient_periods_skipped");
  r.measured_periods = f.get<std::size_t>("measured_periods");
  r.conveying_velocity_mm_s = f.get<double>("conveying_velocity_mm_s");
  r.conveying_velocity_stddev_mm_s = f.get<double>("conveying_velocity_stddev_mm_s");
  r.conveying_velocity_min_mm_s = f.get<double>("conveying_velocity_min_mm_s");
  r.conveying_velocity_max_mm_s = f.get<double>("conveying_velocity_max_mm_s");
  const nlohmann::json& state = f.at("flow_state");
  if (!state.is_null()) {
    const int n = f.get<int>("flow_state");
    if (n < 1 || n > 3) throw std::runtime_error(where + ": DEM result flow_state " + state.dump() + " is not 1, 2 or 3");
    r.flow_state = static_cast<FlowState>(n);
  }
  r.vibration_strength = f.get<double>("vibration_strength");
  r.vibrated_time_s = f.get<double>("vibrated_time_s");
  r.particles_initial = f.get<std::size_t>("particles_initial");
  r.particles_final = f.get<std::size_t>("particles_final");
  r.discharged_particles = f.get<std::size_t>("discharged_particles");
  r.discharged_mass_kg = f.get<double>("discharged_mass_kg");
  r.steps = f.get<std::uint64_t>("steps");
  r.time_step_s = f.get<double>("time_step_s");
  r.rayleigh_time_step_s = f.get<double>("rayleigh_time_step_s");
  r.wall_time_s = f.get<double>("wall_time_s");
  r.particle_steps_per_s = f.get<double>("particle_steps_per_s");
  r.threads = f.get<int>("threads");
  r.bond_number = f.get_or<double>("bond_number", 0.0);  // results before cohesion: cohesionless
  r.settled_from = f.get<std::string>("settled_from");
  r.settle_time_s = f.get<double>("settle_time_s");
  r.settle_kinetic_energy_ratio = f.get<double>("settle_kinetic_energy_ratio");
  if (j.contains("repose_angle_deg")) r.repose_angle_deg = f.get<double>("repose_angle_deg");
  if (j.contains("settle_wall_time_s")) r.settle_wall_time_s = f.get<double>("settle_wall_time_s");
  r.dem_settings = f.at("dem_settings");
  r.scenario = f.at("scenario");
  r.provenance = prov;
  if (r.engine == liggghts_engine_name) {
    LiggghtsRunFacts l;
    l.mpi_ranks = f.get<int>("mpi_ranks");
    l.memory_per_rank_mb = f.get<double>("memory_per_rank_mb");
    l.settled_here = f.get<bool>("settled_here");
    l.plan = f.at("liggghts_plan");
    r.liggghts = l;
  }
  return r;
}

void write_dem_result(const fs::path& dir, const DemResult& r) {
  write_file_atomically(dir / result_file, to_json(r).dump(2) + "\n");
}

DemResult read_dem_result(const fs::path& dir) {
  const fs::path path = dir / result_file;
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(read_text_file(path.string()));
  } catch (const nlohmann::json::exception& e) {
    throw std::runtime_error(path.string() + ": malformed JSON: " + e.what());
  }
  return dem_result_from_json(j, path.string());
}

}  // namespace vibcon::dem
