// Steady-state response of the trough's base-excited bending modes.
#include "core/trough_modes.hpp"

#include <cmath>
#include <string>

#include "core/input_error.hpp"

namespace vibcon {

namespace {
std::complex<double> mode_transfer(const TroughMode& m, double f) {
  const double rho = f / m.frequency_hz;
  return m.coupling * rho * rho / std::complex<double>(1.0 - rho * rho, 2.0 * m.damping_ratio * rho);
}

void validate_mode(const TroughMode& m, const std::string& prefix) {
  require_positive(prefix + "frequency_hz", m.frequency_hz);
  require_positive(prefix + "damping_ratio", m.damping_ratio);
  require_finite(prefix + "coupling", m.coupling);
}
}  // namespace

std::complex<double> TroughModes::transfer(double frequency_hz) const {
  std::complex<double> h = mode_transfer(first, frequency_hz);
  if (second) h += mode_transfer(*second, frequency_hz);
  return h;
}

NormalMotion TroughModes::normal_motion(double frequency_hz) const {
  const std::complex<double> h = transfer(frequency_hz);
  return {std::abs(h), std::abs(h) > 0.0 ? std::arg(h) : 0.0};
}

double oblique_angle_rad(const TroughModes& modes, double frequency_hz) {
  return std::atan(modes.normal_motion(frequency_hz).amplitude_ratio);
}

Drive modal_drive(double amplitude_m, double frequency_hz, const TroughModes& modes) {
  return Drive(amplitude_m, frequency_hz, modes.normal_motion(frequency_hz));
}

void validate(const TroughModes& modes, const char* table) {
  const std::string t = std::string(table) + ".";
  validate_mode(modes.first, t + "first_");
  if (modes.second) validate_mode(*modes.second, t + "second_");
}

}  // namespace vibcon
