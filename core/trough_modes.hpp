// The trough's modal response: its bending modes, excited by the drive's motion along the
// floor, give the normal motion Z(t) = r(f) A sin(omega t + psi(f)) that makes the resultant
// vibration oblique near the first resonance (63 Hz, included angle ~11 deg at 65 Hz in the
// paper's Fig. 8). Each mode k is a base-excited oscillator in its modal coordinate q_k:
//   q_k'' + 2 zeta_k omega_k q_k' + omega_k^2 q_k = -c_k X''(t),   Z = sum_k q_k,
// so in steady state Z / X = sum_k c_k rho_k^2 / (1 - rho_k^2 + 2 i zeta_k rho_k),
// rho_k = f / f_k: in phase and ~c rho^2 well below resonance, c / (2 zeta) lagging 90 deg at
// it, tending to -c (anti-phase) above it. The coupling c_k lumps the mode shape at the bed and
// the eccentricity of the drive; it is a free parameter, like the damping ratio.
#pragma once
#include <complex>
#include <optional>

#include "core/drive.hpp"

namespace vibcon {

struct TroughMode {
  double frequency_hz;
  double damping_ratio;
  double coupling;
};

struct TroughModes {
  // Defaults: the paper's first FEM frequency, a damping ratio typical of a bolted resin
  // trough, and the coupling that gives |Z/X| = tan(11 deg) = 0.194 at 65 Hz.
  static constexpr double default_first_frequency_hz = 63.0;
  static constexpr double default_damping_ratio = 0.05;
  static constexpr double default_coupling = 0.0222;
  static constexpr double default_second_frequency_hz = 454.0;

  TroughMode first{default_first_frequency_hz, default_damping_ratio, default_coupling};
  std::optional<TroughMode> second;  // the paper's 454 Hz mode, when wanted

  // Z / X as a complex ratio at drive frequency f.
  std::complex<double> transfer(double frequency_hz) const;
  // Amplitude ratio r and phase psi (lead of Z over X, in (-pi, pi]) at f.
  NormalMotion normal_motion(double frequency_hz) const;
};

// Included angle of the resultant vibration to the trough axis, atan(r), at f.
double oblique_angle_rad(const TroughModes& modes, double frequency_hz);

// A drive of amplitude A and frequency f whose normal component is the modal response.
Drive modal_drive(double amplitude_m, double frequency_hz, const TroughModes& modes);

// InputError for natural frequency <= 0, damping ratio <= 0 or a non-finite coupling; `table`
// names the fields in messages ("trough_modes").
void validate(const TroughModes& modes, const char* table = "trough_modes");

}  // namespace vibcon
