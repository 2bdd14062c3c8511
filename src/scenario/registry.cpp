// The list of case kinds. A new kind is one file (NAME_case.cpp, defining `Kind NAME_kind()`)
// plus its two lines here (docs/developer-guide.md).
#include "uwblast/scenario/kind.hpp"

namespace uwb::scenario {

Kind bubble_kind();   // spherical bubble ODE (Rayleigh–Plesset / Keller–Miksis)
Kind coupled_kind();  // blocks in a water tank with the CFD–DEM coupling (src/cfddem)
Kind dem_kind();      // DEM only: clumps, walls, fills (src/dem)
Kind repose_kind();   // angle-of-repose calibration test (SPEC 4)
Kind blast_kind();    // the underwater bench blast (SPEC 1-3), coupled CFD-DEM
Kind fluid_kind();    // the two-phase fluid solver alone (src/fluid)
Kind field_kind();    // a field-scale channel bench: delayed holes, fragments (issue 17)

const std::vector<Kind>& all_kinds() {
  static const std::vector<Kind> kinds = {
      bubble_kind(), coupled_kind(), dem_kind(),   repose_kind(),
      blast_kind(),  fluid_kind(),   field_kind(),
  };
  return kinds;
}

}  // namespace uwb::scenario
