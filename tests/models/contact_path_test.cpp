// The sphere-centre path: continuity, distance to the floor, and the valley corner.
#include <catch2/catch.hpp>

#include <cmath>

#include "core/input_error.hpp"
#include "models/contact_path.hpp"

using vibcon::ContactPath;
using vibcon::FinProfile;
using vibcon::PathPiece;
using Catch::Matchers::WithinAbs;

TEST_CASE("the centre path stays one radius from the floor everywhere") {
  const auto fins = FinProfile::sawtooth(2.0, 0.5, 0.4e-3);
  for (double r : {0.0, 0.05e-3}) {
    const ContactPath path(fins, r);
    for (double x = -1.0e-3; x < 2.0e-3; x += 0.0137e-3) {
      const Eigen::Vector2d c(x, path.height(x));
      CHECK_THAT(fins.nearest_point(c).distance, WithinAbs(r, 1e-12));
    }
  }
}

TEST_CASE("segments chain continuously with matching tangents at smooth junctions") {
  const ContactPath path(FinProfile::sawtooth(2.0, 0.5, 0.4e-3), 0.05e-3);
  auto seg = path.segment(0, PathPiece::TipArc);
  for (int i = 0; i < 9; ++i) {
    const auto nx = path.next(seg);
    CHECK((seg.position(seg.length) - nx.position(0.0)).norm() < 1e-12);
    if (path.junction_after(seg) == vibcon::Junction::Smooth)
      CHECK((seg.tangent(seg.length) - nx.tangent(0.0)).norm() < 1e-9);
    CHECK(path.previous(nx).piece == seg.piece);
    CHECK(path.previous(nx).period == seg.period);
    seg = nx;
  }
}

TEST_CASE("a sphere too large for the valley is refused") {
  CHECK_THROWS_AS(ContactPath(FinProfile::sawtooth(2.0, 0.5, 0.4e-3), 0.6e-3), vibcon::InputError);
}
