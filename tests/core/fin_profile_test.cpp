// FinProfile: pitch, heights, faces and nearest points against hand-worked geometry.
#include <catch2/catch.hpp>

#include <cmath>

#include "core/fin_profile.hpp"
#include "core/input_error.hpp"

using vibcon::FaceKind;
using vibcon::FinProfile;
using Catch::Matchers::WithinAbs;

TEST_CASE("paper fins have a 1 mm pitch and the documented orientation") {
  const auto p = FinProfile::sawtooth(2.0, 0.5, 0.4e-3);
  CHECK_THAT(p.pitch_m(), WithinAbs(1.0e-3, 1e-15));
  CHECK_THAT(p.steep_run_m(), WithinAbs(0.2e-3, 1e-15));
  // Tip at 0, steep drop to the valley at 0.2 mm, gentle rise to the next tip at 1 mm.
  CHECK_THAT(p.floor_height_m(0.0), WithinAbs(0.4e-3, 1e-15));
  CHECK_THAT(p.floor_height_m(0.1e-3), WithinAbs(0.2e-3, 1e-15));
  CHECK_THAT(p.floor_height_m(0.2e-3), WithinAbs(0.0, 1e-15));
  CHECK_THAT(p.floor_height_m(0.6e-3), WithinAbs(0.2e-3, 1e-15));
  CHECK_THAT(p.floor_height_m(-0.4e-3), WithinAbs(0.2e-3, 1e-15));  // periodic
  CHECK(p.face_at(0.1e-3).kind == FaceKind::Steep);
  CHECK(p.face_at(0.5e-3).kind == FaceKind::Gentle);
  // The steep face pushes +x: its normal has a positive x component.
  CHECK(p.face_at(0.1e-3).normal.x() > 0.0);
  CHECK(p.face_at(0.5e-3).normal.x() < 0.0);
}

TEST_CASE("nearest point sees the fin tip as an edge with a radial normal") {
  const auto p = FinProfile::sawtooth(2.0, 0.5, 0.4e-3);
  const Eigen::Vector2d q(0.0, 0.5e-3);  // straight above a tip
  const auto fp = p.nearest_point(q);
  CHECK(fp.on_edge);
  CHECK_THAT(fp.distance, WithinAbs(0.1e-3, 1e-12));
  CHECK_THAT(fp.normal.y(), WithinAbs(1.0, 1e-12));
  // Above the middle of a gentle face: the face normal, distance along it.
  const Eigen::Vector2d q2(0.6e-3, 0.2e-3 + 0.05e-3 / std::cos(std::atan(0.5)));
  const auto fp2 = p.nearest_point(q2);
  CHECK_FALSE(fp2.on_edge);
  CHECK_THAT(fp2.distance, WithinAbs(0.05e-3, 1e-12));
}

TEST_CASE("smooth floor is flat and fins reject non-positive slopes") {
  const auto s = FinProfile::smooth();
  CHECK(s.is_smooth());
  CHECK(s.floor_height_m(1.234) == 0.0);
  CHECK_THROWS_AS(FinProfile::sawtooth(0.0, 0.5, 0.4e-3), vibcon::InputError);
  CHECK_THROWS_AS(FinProfile::sawtooth(2.0, -1.0, 0.4e-3), vibcon::InputError);
  CHECK_THROWS_AS(FinProfile::sawtooth(2.0, 0.5, 0.0), vibcon::InputError);
  CHECK_THROWS_AS(FinProfile::sawtooth(std::nan(""), 0.5, 0.4e-3), vibcon::InputError);
}
