#pragma once
// The plaster skin on the bench's front and top faces as a bonded layer (SPEC 2.3): a strip of
// plaster across every joint between two neighbouring face blocks, and from each edge block to
// the bench (the cavity's plates and the concrete below and behind). docs/theory.md, "Plaster
// skin".
#include <vector>

#include "uwblast/dem/system.hpp"
#include "uwblast/fluid/solver.hpp"
#include "uwblast/scenario/blast/bench.hpp"

namespace uwb::scenario::blast {

struct PlasterSkin {
  double thickness = 0;              // m; 0: no skin (released at detonation)
  double tensile_strength = 0;       // Pa
  double youngs_modulus = 0;         // Pa
  bool seals = false;                // it also closes the fluid's faces (PlasterSeal)
  bool seal_opens_at_break = false;  // a face opens at its first broken strip, not its cracks' area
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

/// The skin as a seal (bench.plaster_seals): the fluid's faces over each skin block's outer face
/// stay closed while the skin holds there (fluid::Solver::set_membrane). A face opens for good
/// once the cracks of the broken strips on its edges (each strip's opening |d| times the block
/// size, half of it for a joint shared by two blocks) give as much open area as the pores the
/// fluid model puts under it, eps_min a^2; or, with `opens_at_break`, at its first broken strip.
class PlasterSeal {
 public:
  PlasterSeal() = default;  // no seal
  /// From the bonds add_plaster_bonds made (`faces`, in bond order) on the stack's lattice.
  PlasterSeal(const BenchGeometry& g, const dem::BondSet& bonds,
              const std::vector<PlasterFace>& faces, double eps_min, bool opens_at_break);
  /// Closes the faces still sealed (calls the fluid only on a change).
  void apply(const dem::System& dem, fluid::Solver& fluid);
  std::size_t sealed() const;  // blocks' faces sealed at the last apply
  /// The faces opened so far (what apply cannot re-derive from the blocks: cracks do not heal).
  void save(checkpoint::Writer& w) const;
  void load(const checkpoint::Reader& r);

 private:
  struct Strip {
    std::size_t bond;
    double share;  // of its crack's area that vents this face: 1/2 for a joint, 1 at the bench
  };
  struct Patch {
    fluid::MembranePatch face;
    std::vector<Strip> strips;
  };
  bool opens(const Patch& p, const dem::System& dem) const;
  std::vector<Patch> patches_;
  double open_area_ = 0;   // eps_min a^2, m^2
  double block_size_ = 0;  // a, m
  bool at_break_ = false;
  std::vector<char> opened_;  // for good (the checkpoint's)
  std::vector<char> sealed_;  // as last applied (empty before the first apply)
};

}  // namespace uwb::scenario::blast
