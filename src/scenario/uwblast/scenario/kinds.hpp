#pragma once
#include "uwblast/scenario/kind.hpp"

namespace uwb::scenario {
Kind bubble_kind();  // spherical bubble ODE (Rayleigh–Plesset / Keller–Miksis)
Kind dem_kind();     // DEM only: clumps, walls, fills (src/dem)
Kind fluid_kind();   // the two-phase fluid solver alone (src/fluid)
}  // namespace uwb::scenario
