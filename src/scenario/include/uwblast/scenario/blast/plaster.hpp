#pragma once
// The plaster skin on the bench's front and top faces as a bonded layer (SPEC 2.3): a strip of
// plaster across every joint between two neighbouring face blocks, and from each edge block to
// the bench (the cavity's plates and the concrete below and behind). docs/theory.md, "Plaster
// skin".
#include <vector>

#include "uwblast/dem/system.hpp"
#include "uwblast/scenario/blast/bench.hpp"

namespace uwb::scenario::blast {

struct PlasterSkin {
  double thickness = 0;         // m; 0: no skin (released at detonation)
  double tensile_strength = 0;  // Pa
  double youngs_modulus = 0;    // Pa
  /// One joint's strip: section t a, strength sigma t a, stiffness E t a / a over the strip
  /// from face centre to face centre (a the block size).
  double break_force(double block_size) const { return tensile_strength * thickness * block_size; }
  double stiffness() const { return youngs_modulus * thickness; }
};

/// Which of the faces a bond's strip lies on.
enum class PlasterFace { front, top };

/// Bonds the front and top faces of the placed stack (clump c at initial lattice centre
/// initial[c]); damping ratio zeta on each bond's reduced mass. Returns the face of each bond
/// added, in order.
std::vector<PlasterFace> add_plaster_bonds(dem::System& s, const BenchGeometry& g,
                                           const std::vector<Vec3>& initial,
                                           const PlasterSkin& skin, double zeta);

}  // namespace uwb::scenario::blast
