#pragma once
// A VTK frame of the fluid's cell fields, on one rank or several (the fluid and coupled kinds).
#include <filesystem>
#include <string>
#include <vector>

#include "uwblast/core/vtk.hpp"
#include "uwblast/fluid/solver.hpp"

namespace uwb::scenario {

/// Writes `fields` (over the cells of s.grid(), this rank's part) as vtk/<stem>.vtr under `dir`
/// on one rank; on several, each rank's own cells as vtk/<stem>_<rank>.vtr and, on rank 0,
/// vtk/<stem>.pvtr, which ParaView opens as one grid. Returns the file a .pvd lists (relative
/// to dir). Collective.
std::string write_fluid_frame(const fluid::Solver& s, const std::filesystem::path& dir,
                              const std::string& stem, std::vector<vtk::Field> fields);

}  // namespace uwb::scenario
