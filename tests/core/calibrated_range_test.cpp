// The calibrated range (core/calibrated_range): the box of the data's operating points, a point
// inside it, each quantity that leaves it named with its side, Gamma outside though A and f are
// each inside, and the floor kinds.
#include <catch2/catch.hpp>

#include <algorithm>

#include "core/calibrated_range.hpp"
#include "core/design_variables.hpp"
#include "core/input_error.hpp"
#include "core/metrics.hpp"

using namespace vibcon;

namespace {

Scenario at(double amplitude_mm, double frequency_hz, double incline_deg = 5.0) {
  Scenario s = paper_scenario();
  set_design_variable(s, "amplitude_mm", amplitude_mm);
  set_design_variable(s, "frequency_hz", frequency_hz);
  set_design_variable(s, "incline_deg", incline_deg);
  return s;
}

const QuantityRange& find(const CalibratedRange& r, const std::string& name) {
  const auto it = std::find_if(r.ranges.begin(), r.ranges.end(),
                               [&](const QuantityRange& q) { return q.name == name; });
  REQUIRE(it != r.ranges.end());
  return *it;
}

bool mentions(const std::vector<std::string>& lines, const std::string& what) {
  return std::any_of(lines.begin(), lines.end(),
                     [&](const std::string& l) { return l.find(what) != std::string::npos; });
}

}  // namespace

TEST_CASE("calibrated range: the box of the data, its own points inside") {
  const std::vector<Scenario> data{at(0.2, 70.0, 3.0), at(0.6, 40.0, 7.0), at(0.4, 50.0)};
  const CalibratedRange r = calibrated_range_of(data);
  CHECK(find(r, "amplitude_mm").lower == Approx(0.2));
  CHECK(find(r, "amplitude_mm").upper == Approx(0.6));
  CHECK(find(r, "frequency_hz").lower == Approx(40.0));
  CHECK(find(r, "incline_deg").upper == Approx(7.0));
  // Gamma: 3.87 at 0.6 mm and 40 Hz, 4.03 at 0.4 mm and 50 Hz.
  CHECK(find(r, "vibration_strength").lower == Approx(vibration_strength(data[1])));
  CHECK(find(r, "vibration_strength").upper == Approx(vibration_strength(data[2])));
  CHECK(find(r, "tan_alpha").lower == Approx(2.0));
  CHECK(find(r, "gravity_m_s2").upper == Approx(paper_scenario().gravity()));
  CHECK(r.fins);
  CHECK_FALSE(r.smooth_floor);
  for (const Scenario& s : data) CHECK(outside_calibrated_range(r, s).empty());
  CHECK(outside_calibrated_range(r, at(0.3, 57.0, 4.0)).empty());  // Gamma 3.92
}

TEST_CASE("calibrated range: what leaves it is named, Gamma included") {
  const CalibratedRange r = calibrated_range_of({at(0.2, 70.0), at(0.6, 40.0)});
  // A and f each inside, but Gamma = 0.6 mm (2 pi 70 Hz)^2 / g = 11.8 above the data's 3.9.
  const auto strong = outside_calibrated_range(r, at(0.6, 70.0));
  REQUIRE(strong.size() == 1);
  CHECK(mentions(strong, "vibration_strength"));
  CHECK(mentions(strong, "above"));
  const auto big = outside_calibrated_range(r, at(1.0, 40.0, 2.0));
  CHECK(mentions(big, "amplitude_mm = 1 is above the calibrated 0.2..0.6"));
  CHECK(mentions(big, "incline_deg = 2 is below"));
  Scenario moon = at(0.3, 57.0);
  moon.environment.gravity_m_s2 = 1.62;
  CHECK(mentions(outside_calibrated_range(r, moon), "gravity_m_s2 = 1.62 is below"));
  Scenario fins = at(0.3, 57.0);  // Gamma 3.92, inside the data's 3.87..3.94
  set_design_variable(fins, "tan_beta", 0.8);
  CHECK(outside_calibrated_range(r, fins) == std::vector<std::string>{
                                                 "tan_beta = 0.8 is above the calibrated 0.5..0.5"});
}

TEST_CASE("calibrated range: floor kinds the data never had, and no data at all") {
  const CalibratedRange finned = calibrated_range_of({at(0.4, 40.0)});
  Scenario smooth = at(0.4, 40.0);
  smooth.trough.fins = FinProfile::smooth();
  CHECK(mentions(outside_calibrated_range(finned, smooth), "smooth floor"));
  const CalibratedRange flat = calibrated_range_of({smooth});
  CHECK_FALSE(flat.fins);
  CHECK(std::none_of(flat.ranges.begin(), flat.ranges.end(),
                     [](const QuantityRange& q) { return is_fin_quantity(q.name); }));
  CHECK(mentions(outside_calibrated_range(flat, at(0.4, 40.0)), "finned floor"));
  CHECK(outside_calibrated_range(flat, smooth).empty());
  CHECK_THROWS_AS(calibrated_range_of({}), InputError);
}
