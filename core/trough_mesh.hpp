// Triangle meshes of the trough surfaces (finned floor, side walls, end walls, cover), built
// from the one FinProfile, for the STL files an external DEM engine or a viewer reads.
// Every triangle is wound so that its right-hand normal points into the trough. Edges are
// shared exactly: the side walls and the cover are cut at the floor polyline's x values, so
// the closed trough (cover present, discharge end closed) is a watertight surface.
#pragma once
#include <Eigen/Core>
#include <filesystem>
#include <string>
#include <vector>

namespace vibcon {

struct Trough;

struct Triangle {
  Eigen::Vector3d a, b, c;
  Eigen::Vector3d normal() const;  // unit, (b - a) x (c - a)
};

struct TroughMesh {
  std::vector<Triangle> floor;
  std::vector<Triangle> side_walls;
  std::vector<Triangle> end_walls;  // the +x wall is left out when the discharge end is open
  std::vector<Triangle> cover;      // empty when the trough has no cover plate
  double top_m = 0.0;               // height of the walls' upper edge above the valley floor
};

// The trough in its own frame: x in [-L/2, L/2], y in [-W/2, W/2], z from the floor. The walls
// reach up to the cover plate, or to wall_height_m where there is none (then the top is open).
// InputError when wall_height_m is needed and does not clear the fin tips.
TroughMesh trough_mesh(const Trough& trough, double wall_height_m);

// ASCII STL with 17 significant digits, so the floor keeps z(x) to round-off.
void write_stl(const std::filesystem::path& path, const std::string& solid_name,
               const std::vector<Triangle>& triangles);

}  // namespace vibcon
