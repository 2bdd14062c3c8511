#include "uwblast/scenario/still_water.hpp"

namespace uwb::scenario {

void set_still_water_buoyancy(dem::System& s, double rho_water, const Vec3& g, double water_level) {
  const auto vol = s.volume();
  for (std::size_t c = 0; c < s.num_clumps(); ++c)
    s.external_force()[c] = s.position()[c].z < water_level ? -rho_water * vol[c] * g : Vec3{};
}

}  // namespace uwb::scenario
