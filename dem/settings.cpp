// Range checks of the DEM settings against the scenario they will run.
#include "dem/settings.hpp"

#include <algorithm>
#include <string>

#include "core/input_error.hpp"
#include "core/scenario.hpp"
#include "core/units.hpp"

namespace vibcon::dem {

const char* rolling_model_name(RollingModel m) {
  return m == RollingModel::RelativeSpin ? "relative_spin" : "own_spin";
}

RollingModel rolling_model_from_name(const std::string& name) {
  if (name == "relative_spin") return RollingModel::RelativeSpin;
  if (name == "own_spin") return RollingModel::OwnSpin;
  throw_bad_field("dem.rolling_model", "\"" + name + "\"", "must be relative_spin or own_spin");
}

void validate(const DemSettings& d, const Scenario& s) {
  require_in_open("dem.rayleigh_fraction", d.rayleigh_fraction, 0.0, 1.0);
  require_non_negative("dem.time_step_s", d.time_step_s);
  require_positive("dem.min_steps_per_contact", d.min_steps_per_contact);
  require_in_open("dem.skin_fraction", d.skin_fraction, 0.0, 2.0);
  require_in_open("dem.max_overlap_fraction", d.max_overlap_fraction, 0.0, 1.0);
  require_positive("dem.hopper_radius_mm", units::m_to_mm(d.hopper_radius_m));
  require_positive("dem.hopper_max_height_mm", units::m_to_mm(d.hopper_max_height_m));
  require_finite("dem.hopper_center_x_mm", d.hopper_center_x_m);
  require_positive("dem.settle_ke_ratio", d.settle_ke_ratio);
  require_non_negative("dem.settle_hold_time_s", d.settle_hold_time_s);
  require_positive("dem.settle_max_time_s", d.settle_max_time_s);
  if (d.transient_periods < 0)
    throw_bad_field("dem.transient_periods", d.transient_periods, "must be >= 0");
  require_non_negative("dem.drive_ramp_periods", d.drive_ramp_periods);

  const double d_max = s.bed.diameter_max_m;
  if (!(d_max > 0.0))
    throw_bad_field("bed.particle_diameter_mm", units::m_to_mm(d_max), "the DEM needs spheres, > 0");
  const FinProfile& f = s.trough.fins;
  if (!f.is_smooth() && 0.5 * d_max >= std::min(f.steep_run_m(), f.gentle_run_m()))
    throw_bad_field("bed.diameter_max_mm", units::m_to_mm(d_max),
                    "the DEM floor needs a particle radius below both fin face runs (" +
                        std::to_string(units::m_to_mm(std::min(f.steep_run_m(), f.gentle_run_m()))) +
                        " mm)");
  const double cutoff = d_max * (1.0 + d.skin_fraction);
  if (d.periodic) {
    if (d.periodic_pitches < 1)
      throw_bad_field("dem.periodic_pitches", d.periodic_pitches, "must be >= 1");
    require_positive("dem.periodic_width_mm", units::m_to_mm(d.periodic_width_m));
    const double lx = f.is_smooth() ? d.periodic_pitches * 1e-3 : d.periodic_pitches * f.pitch_m();
    if (lx < 3.0 * cutoff)
      throw_bad_field("dem.periodic_pitches", d.periodic_pitches,
                      "the periodic length must be at least 3 neighbour cutoffs");
    if (d.periodic_width_m < 3.0 * cutoff)
      throw_bad_field("dem.periodic_width_mm", units::m_to_mm(d.periodic_width_m),
                      "must be at least 3 neighbour cutoffs (" +
                          std::to_string(units::m_to_mm(3.0 * cutoff)) + " mm)");
    if (!(s.bed.depth_m > f.height_m()))
      throw_bad_field("bed.depth_mm", units::m_to_mm(s.bed.depth_m),
                      "the periodic cell needs a bed depth above the fin tips");
  } else {
    if (d.hopper_radius_m + 0.5 * d_max > 0.5 * s.trough.width_m)
      throw_bad_field("dem.hopper_radius_mm", units::m_to_mm(d.hopper_radius_m),
                      "the hopper must fit inside the trough width");
    if (std::abs(d.hopper_center_x_m) + d.hopper_radius_m > 0.5 * s.trough.length_m)
      throw_bad_field("dem.hopper_center_x_mm", units::m_to_mm(d.hopper_center_x_m),
                      "the hopper must lie over the trough");
  }
}

}  // namespace vibcon::dem

namespace vibcon::dem {

nlohmann::json settings_to_json(const DemSettings& d) {
  nlohmann::json j = {{"rayleigh_fraction", d.rayleigh_fraction},
          {"time_step_s", d.time_step_s},
          {"min_steps_per_contact", d.min_steps_per_contact},
          {"skin_fraction", d.skin_fraction},
          {"max_overlap_fraction", d.max_overlap_fraction},
          {"rolling_model", rolling_model_name(d.rolling_model)},
          {"hopper_radius_mm", units::m_to_mm(d.hopper_radius_m)},
          {"hopper_max_height_mm", units::m_to_mm(d.hopper_max_height_m)},
          {"hopper_center_x_mm", units::m_to_mm(d.hopper_center_x_m)},
          {"settle_ke_ratio", d.settle_ke_ratio},
          {"settle_hold_time_s", d.settle_hold_time_s},
          {"settle_max_time_s", d.settle_max_time_s},
          {"periodic", d.periodic},
          {"periodic_pitches", d.periodic_pitches},
          {"periodic_width_mm", units::m_to_mm(d.periodic_width_m)},
          {"transient_periods", d.transient_periods}};
  // Only a soft start is named, so that every run made before the option existed keeps its
  // set-up hash and cache key.
  if (d.drive_ramp_periods > 0.0) j["drive_ramp_periods"] = d.drive_ramp_periods;
  return j;
}

}  // namespace vibcon::dem
