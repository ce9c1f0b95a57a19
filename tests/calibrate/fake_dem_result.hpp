// A DEM result as the campaign tests' stand-in engines write it: v_c decided by the amplitude,
// 4 measured periods in State 3.
#pragma once
#include "dem/result.hpp"

namespace vibcon::calibrate::testing {

inline dem::DemResult fake_dem_result(double v_c_mm_s) {
  dem::DemResult r;
  r.conveying_velocity_mm_s = v_c_mm_s;
  r.conveying_velocity_stddev_mm_s = 0.1;
  r.measured_periods = 4;
  r.flow_state = FlowState::Conveyed;
  r.wall_time_s = 12.0;
  return r;
}

}  // namespace vibcon::calibrate::testing
