// The trough's prescribed motion: X(t) = A sin(omega t) along the floor and, when the trough
// also moves normally (its bending mode), Z(t) = r A sin(omega t + psi). One object gives the
// displacement, velocity and acceleration to the reduced models, the DEM walls and any export.
#pragma once

namespace vibcon {

struct NormalMotion {
  double amplitude_ratio = 0.0;  // r = Z amplitude / X amplitude
  double phase_rad = 0.0;        // psi, lead of Z over X
};

class Drive {
 public:
  Drive(double amplitude_m, double frequency_hz, NormalMotion normal = {});

  double amplitude_m() const { return amplitude_m_; }
  double frequency_hz() const { return frequency_hz_; }
  double omega() const { return omega_; }
  double period_s() const { return 1.0 / frequency_hz_; }
  const NormalMotion& normal() const { return normal_; }
  bool has_normal_motion() const { return normal_.amplitude_ratio != 0.0; }
  // Peak acceleration along the floor, A omega^2.
  double peak_acceleration() const { return amplitude_m_ * omega_ * omega_; }

  double x(double t) const;
  double x_velocity(double t) const;
  double x_acceleration(double t) const;
  double z(double t) const;
  double z_velocity(double t) const;
  double z_acceleration(double t) const;

 private:
  double amplitude_m_;
  double frequency_hz_;
  double omega_;
  NormalMotion normal_;
};

}  // namespace vibcon
