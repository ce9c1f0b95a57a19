// Sinusoidal trough motion and its derivatives.
#include "core/drive.hpp"

#include <cmath>

#include "core/input_error.hpp"
#include "core/units.hpp"

namespace vibcon {

Drive::Drive(double amplitude_m, double frequency_hz, NormalMotion normal)
    : amplitude_m_(amplitude_m),
      frequency_hz_(frequency_hz),
      omega_(2.0 * units::pi * frequency_hz),
      normal_(normal) {
  // Vibratory conveyors run at 0.01-10 mm and 1-1000 Hz; the ranges leave a decade on each
  // side and refuse what no vibrator makes (a 1e5 Hz drive, a 1 m stroke), where the models'
  // time scales run out of the integrators' reach.
  // Below a nanometre (atomic scale) the integrators' tolerances, scaled by A, vanish.
  require_in_closed("drive.amplitude_mm", amplitude_m * 1e3, 1e-6, 100.0);
  require_in_closed("drive.frequency_hz", frequency_hz, 0.1, 10000.0);
  require_in_closed("drive.normal_amplitude_ratio", normal.amplitude_ratio, 0.0, 10.0);
  require_finite("drive.normal_phase_deg", normal.phase_rad);
}

double Drive::x(double t) const { return amplitude_m_ * std::sin(omega_ * t); }
double Drive::x_velocity(double t) const { return amplitude_m_ * omega_ * std::cos(omega_ * t); }
double Drive::x_acceleration(double t) const {
  return -amplitude_m_ * omega_ * omega_ * std::sin(omega_ * t);
}

double Drive::z(double t) const {
  return normal_.amplitude_ratio * amplitude_m_ * std::sin(omega_ * t + normal_.phase_rad);
}
double Drive::z_velocity(double t) const {
  return normal_.amplitude_ratio * amplitude_m_ * omega_ *
         std::cos(omega_ * t + normal_.phase_rad);
}
double Drive::z_acceleration(double t) const {
  // The models evaluate it inside every right-hand side: skip the sine for a purely axial drive.
  if (normal_.amplitude_ratio == 0.0) return 0.0;
  return -normal_.amplitude_ratio * amplitude_m_ * omega_ * omega_ *
         std::sin(omega_ * t + normal_.phase_rad);
}

}  // namespace vibcon
