#pragma once
// The blocks' buoyancy in still water while a stack or a bench settles, before the fluid
// solver exists (its pressure gradient gives the buoyancy once the shot starts).
#include "uwblast/core/vec3.hpp"
#include "uwblast/dem/system.hpp"

namespace uwb::scenario {

/// -rho_water V g on every block whose centre lies below `water_level`, as its external force.
void set_still_water_buoyancy(dem::System& s, double rho_water, const Vec3& g, double water_level);

}  // namespace uwb::scenario
