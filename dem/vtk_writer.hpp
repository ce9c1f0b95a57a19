// VTK legacy files for ParaView: the particles (radius, velocity, force, id), the contact
// network as lines carrying the normal force (the force chains of the paper's Fig. 12-13),
// and the trough's floor surface from FinProfile::polyline at its current displacement.
#pragma once
#include <filesystem>

namespace vibcon::dem {

class DemSystem;

void write_particles_vtk(const std::filesystem::path& path, const DemSystem& sys);
void write_contacts_vtk(const std::filesystem::path& path, const DemSystem& sys);
void write_trough_vtk(const std::filesystem::path& path, const DemSystem& sys);

}  // namespace vibcon::dem
