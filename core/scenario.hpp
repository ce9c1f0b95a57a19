// A Scenario is everything one run needs: trough, drive, material, bed and environment.
// Every model, the DEM, the optimiser and the exporters take this one description.
#pragma once
#include <string>

#include "core/bed.hpp"
#include "core/drive.hpp"
#include "core/environment.hpp"
#include "core/material.hpp"
#include "core/trough_modes.hpp"
#include "core/trough.hpp"

namespace vibcon {

struct Scenario {
  std::string name = "paper-trough";
  std::string source = "built-in";  // file it was read from, for messages and provenance
  Trough trough;
  Drive drive{0.4e-3, 40.0};
  Material material;
  Bed bed;
  Environment environment;
  // The trough's bending modes; when given, the drive's normal motion is their response at the
  // drive frequency (see drive_at), so every model and the DEM see the same resultant motion.
  std::optional<TroughModes> trough_modes;

  double gravity() const { return environment.gravity_m_s2; }
  // Gravity in the trough frame: (-g sin theta, -g cos theta).
  double gravity_along() const;
  double gravity_normal() const;
};

// The drive at amplitude A and frequency f with this scenario's normal motion: the modal
// response at f when trough_modes is given, else the drive's fixed ratio and phase. Every
// change of A or f (overrides, sweeps) goes through here so the modal Z follows f.
Drive drive_at(const Scenario& s, double amplitude_m, double frequency_hz);

// The paper's set-up (Sec. II, Table 3) at A = 0.4 mm, f = 40 Hz, theta = 5 deg.
Scenario paper_scenario();

// Throws InputError naming the first bad field and its allowed range.
void validate(const Scenario& s);

}  // namespace vibcon
