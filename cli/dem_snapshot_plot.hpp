// A DEM run's particle snapshot (dem/vtk_writer's files) as a gnuplot side view: the spheres at
// their size, coloured by their velocity along the trough, over the floor at that moment.
#pragma once
#include <filesystem>
#include <string>
#include <vector>

namespace vibcon::cli {

// The particles_NNNNNN.vtk files of a run folder's vtk/, in time order; empty when it wrote none.
std::vector<std::filesystem::path> particle_snapshots(const std::filesystem::path& run_dir);

struct SnapshotPlot {
  std::string script;       // the body for render_plot
  std::size_t particles = 0, drawn = 0;  // drawn < particles when thinned for the page
};

// Reads `particles_vtk` (and the trough file written beside it, when there is one) and writes
// the data files the script reads to `data_prefix`.*; `title` heads the plot.
SnapshotPlot plan_snapshot_plot(const std::filesystem::path& particles_vtk, const std::string& data_prefix,
                                const std::string& title, std::size_t max_drawn = 20000);

}  // namespace vibcon::cli
