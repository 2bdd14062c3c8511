#pragma once
// The fluid solver's keys of a case file: one declaration (names, units, ranges, defaults, docs)
// that every case kind running the solver puts in its [fluid] section, and the solver
// parameters built from the checked section. Geometry, boundaries, obstacles and gas regions
// are the kind's own.
#include "uwblast/core/config.hpp"
#include "uwblast/core/schema.hpp"
#include "uwblast/fluid/params.hpp"

namespace uwb::fluid {

/// Declares in `fluid` (a kind's [fluid] section) the time stepping (dt_max, cfl,
/// max_gas_pressure_change), the water and air properties, the outlet pressure and the pressure
/// solve's tolerance. dt_max > 0: the kind's default step cap (else the study's).
void declare_fluid_keys(config::Section& fluid, double dt_max = 0);

/// FluidParams with the keys of declare_fluid_keys taken from the checked [fluid] section; the
/// other members keep their defaults.
FluidParams fluid_params(const config::Table& fluid);

}  // namespace uwb::fluid
