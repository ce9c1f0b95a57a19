// Unit conversions at the edges: SI inside the code, the unit in the name outside.
#pragma once
#include <numbers>

namespace vibcon::units {

inline constexpr double pi = std::numbers::pi;
inline constexpr double mm = 1e-3;    // metres per millimetre
inline constexpr double mm3 = 1e-9;   // cubic metres per cubic millimetre
inline constexpr double deg = pi / 180.0;  // radians per degree

constexpr double mm_to_m(double v_mm) { return v_mm * mm; }
constexpr double m_to_mm(double v_m) { return v_m / mm; }
constexpr double deg_to_rad(double v_deg) { return v_deg * deg; }
constexpr double rad_to_deg(double v_rad) { return v_rad / deg; }

}  // namespace vibcon::units
