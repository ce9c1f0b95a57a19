// Reading back the ASCII VTK legacy files that dem/vtk_writer writes: their points and the
// point data (scalars and vectors by name), for what draws a run's snapshots (vibcon report).
#pragma once
#include <array>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

namespace vibcon::dem {

struct VtkPoints {
  std::vector<std::array<double, 3>> points;
  std::map<std::string, std::vector<double>> scalars;                 // one value per point
  std::map<std::string, std::vector<std::array<double, 3>>> vectors;  // one vector per point
};

// std::runtime_error naming the file and what is wrong when it is not such a file or is cut
// short. Sections other than POINTS and POINT_DATA (vertices, lines, polygons) are skipped.
VtkPoints read_vtk_points(const std::filesystem::path& path);

}  // namespace vibcon::dem
