#pragma once
// The ParaView script written beside a DEM run's VTK output (docs/dem/output-and-export.md §7):
// open_in_paraview.py opens the walls (coloured by liner pressure when chute verify wrote
// liner_loads.vtp, else by part) and the particle series (spheres of their radius, coloured by
// speed) with a side view of the chute. The script's text is dem/io/open_in_paraview.py, built in.

#include <filesystem>
#include <string_view>

namespace chute::dem {

/// The text of open_in_paraview.py.
std::string_view paraview_script();

/// Writes `dir`/open_in_paraview.py (whole or not at all, as every dem/io file); returns its name.
/// The script finds the run's files beside itself, so the folder can be moved or copied.
std::filesystem::path write_paraview_script(const std::filesystem::path& dir);

} // namespace chute::dem
