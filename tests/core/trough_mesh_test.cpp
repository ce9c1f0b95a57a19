// The STL surfaces of the trough: watertight where the trough is closed, open exactly where it
// is open (the top without a cover, the discharge end), the floor on the FinProfile's z(x) to
// round-off (also after the STL text round trip), every normal pointing into the trough.
#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

#include "core/input_error.hpp"
#include "core/scenario.hpp"
#include "core/trough_mesh.hpp"

using namespace vibcon;
namespace fs = std::filesystem;

namespace {

using Point = std::tuple<double, double, double>;
Point key(const Eigen::Vector3d& v) { return {v.x(), v.y(), v.z()}; }

std::vector<Triangle> all_of(const TroughMesh& m) {
  std::vector<Triangle> t = m.floor;
  for (const auto* part : {&m.side_walls, &m.end_walls, &m.cover}) t.insert(t.end(), part->begin(), part->end());
  return t;
}

// Directed edge -> how often it occurs. A closed, consistently wound surface has every edge
// exactly once in each direction.
std::map<std::pair<Point, Point>, int> directed_edges(const std::vector<Triangle>& tris) {
  std::map<std::pair<Point, Point>, int> e;
  for (const Triangle& t : tris) {
    ++e[{key(t.a), key(t.b)}];
    ++e[{key(t.b), key(t.c)}];
    ++e[{key(t.c), key(t.a)}];
  }
  return e;
}

// Edges without a partner in the opposite direction: the rim of the surface.
std::vector<std::pair<Point, Point>> open_edges(const std::vector<Triangle>& tris) {
  const auto e = directed_edges(tris);
  std::vector<std::pair<Point, Point>> open;
  for (const auto& [edge, n] : e) {
    REQUIRE(n == 1);  // no edge twice in one direction: consistent winding, no duplicates
    if (!e.count({edge.second, edge.first})) open.push_back(edge);
  }
  return open;
}

Trough paper_trough() { return paper_scenario().trough; }

}  // namespace

TEST_CASE("the closed trough (cover, closed ends) is a watertight, consistently wound surface", "[core][mesh]") {
  Trough t = paper_trough();
  t.cover_height_m = 3e-3;
  const TroughMesh m = trough_mesh(t, 0.0);
  CHECK(m.top_m == 3e-3);
  CHECK(open_edges(all_of(m)).empty());
  // The smooth floor too.
  t.fins = FinProfile::smooth();
  CHECK(open_edges(all_of(trough_mesh(t, 0.0))).empty());
}

TEST_CASE("without a cover the rim is the top and with the discharge open also the +x end", "[core][mesh]") {
  Trough t = paper_trough();
  const double top = 5e-3;
  const auto rim = open_edges(all_of(trough_mesh(t, top)));
  REQUIRE_FALSE(rim.empty());
  for (const auto& [a, b] : rim) {
    CHECK(std::get<2>(a) == top);
    CHECK(std::get<2>(b) == top);
  }
  t.discharge_open = true;
  t.cover_height_m = top;
  const auto end = open_edges(all_of(trough_mesh(t, 0.0)));
  REQUIRE(end.size() == 4);  // the four sides of the missing +x end wall
  for (const auto& [a, b] : end) {
    CHECK(std::get<0>(a) == 0.5 * t.length_m);
    CHECK(std::get<0>(b) == 0.5 * t.length_m);
  }
}

TEST_CASE("the floor mesh lies on z(x) of the FinProfile, also after the STL round trip", "[core][mesh]") {
  const Trough t = paper_trough();
  const TroughMesh m = trough_mesh(t, 5e-3);
  REQUIRE(m.floor.size() == 2 * (t.fins.polyline(-0.5 * t.length_m, 0.5 * t.length_m).size() - 1));
  double worst = 0.0;
  for (const Triangle& tri : m.floor)
    for (const auto* v : {&tri.a, &tri.b, &tri.c}) worst = std::max(worst, std::fabs(v->z() - t.fins.floor_height_m(v->x())));
  CHECK(worst <= 1e-18);  // exact up to the round-off of evaluating z(x) at a vertex

  const fs::path path = fs::temp_directory_path() / "vibcon_floor_test.stl";
  write_stl(path, "floor", m.floor);
  std::ifstream in(path);
  std::string word;
  double worst_read = 0.0;
  std::size_t vertices = 0;
  while (in >> word)
    if (word == "vertex") {
      double x, y, z;
      in >> x >> y >> z;
      worst_read = std::max(worst_read, std::fabs(z - t.fins.floor_height_m(x)));
      ++vertices;
    }
  fs::remove(path);
  CHECK(vertices == 3 * m.floor.size());
  CHECK(worst_read <= 1e-18);
}

TEST_CASE("every normal points into the trough and floor normals are the FinProfile face normals", "[core][mesh]") {
  Trough t = paper_trough();
  t.cover_height_m = 2e-3;
  const TroughMesh m = trough_mesh(t, 0.0);
  for (const Triangle& tri : m.floor) {
    const Eigen::Vector3d c = (tri.a + tri.b + tri.c) / 3.0;
    const Face f = t.fins.face_at(c.x());
    CHECK(tri.normal().x() == Approx(f.normal.x()).margin(1e-12));
    CHECK(tri.normal().z() == Approx(f.normal.y()).margin(1e-12));
    CHECK(std::fabs(tri.normal().y()) < 1e-12);
  }
  // A step along the normal from any triangle's centroid stays inside the trough.
  const double eps = 1e-6;
  for (const Triangle& tri : all_of(m)) {
    const Eigen::Vector3d q = (tri.a + tri.b + tri.c) / 3.0 + eps * tri.normal();
    CHECK(std::fabs(q.x()) < 0.5 * t.length_m);
    CHECK(std::fabs(q.y()) < 0.5 * t.width_m);
    CHECK(q.z() > t.fins.floor_height_m(q.x()));
    CHECK(q.z() < m.top_m);
  }
}

TEST_CASE("walls that do not clear the fin tips are an input error", "[core][mesh]") {
  CHECK_THROWS_AS(trough_mesh(paper_trough(), 0.3e-3), InputError);
}
