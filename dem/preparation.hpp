// Preparation of the bed before vibration, as in the paper: particles generated without
// overlap in a hopper above the middle of the trough (seeded), poured and settled until the
// kinetic energy stays below a threshold. Or, for the periodic cell, a uniform bed of the
// scenario's depth. Also the angle of repose of a settled heap.
#pragma once
#include <cstdint>
#include <functional>

namespace vibcon::dem {

class DemSystem;

// Fills the hopper with the scenario's particle count (sizes uniform in the bed's diameter
// range); InputError when they do not fit. Returns the height of the hopper's top [m].
double generate_hopper(DemSystem& sys, std::uint64_t seed);
// Fills the periodic cell with a bed of the scenario's depth (bed.depth_mm, above the valley
// floor) at its packing fraction. Returns the top of the generated bed [m].
double generate_periodic_bed(DemSystem& sys, std::uint64_t seed);
// Particle count a periodic bed of the scenario's depth holds.
long periodic_bed_particle_count(const DemSystem& sys);

struct SettleReport {
  double time_s = 0.0;      // settling time simulated
  double ke_ratio = 0.0;    // final mean kinetic energy per particle / (m g d)
  std::uint64_t steps = 0;
};

// Steps with the drive off until the mean kinetic energy per particle stays below
// settle_ke_ratio * m g d for settle_hold_time_s, after at least the fall time from
// drop_height_m. std::runtime_error when settle_max_time_s passes first.
// `progress` (may be empty) is called with the settling time now and then.
SettleReport settle(DemSystem& sys, double drop_height_m,
                    const std::function<void(double)>& progress);

// Mean kinetic energy per particle over m g d of the mean particle: the settling measure.
double kinetic_energy_ratio(const DemSystem& sys);

// Angle of repose [deg] of a heap: the slope of its surface (highest particle top in radial
// bins one diameter wide around the heap's axis), fitted between 25% and 75% of its radius.
double repose_angle_deg(const DemSystem& sys);

// The escape ceiling for vibrating this bed with its scenario's drive: a grain the fins throw
// may fly far above the heap it settled in (A = 1 mm at 37 Hz throws some 6 mm up), so the
// highest particle plus the height a launch at three times the trough's peak speed reaches,
// (3 A omega (1 + r))^2 / (2 g); only a grain that really leaves the trough fails the run.
double vibration_ceiling(const DemSystem& sys);

}  // namespace vibcon::dem
