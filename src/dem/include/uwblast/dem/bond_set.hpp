#pragma once
// Bonds: breakable linear springs from a point fixed on one clump to a point fixed on another
// clump or in the world, e.g. the bench's plaster skin across the joints of the stack (part of
// dem::System; docs/theory.md, "Plaster skin").
#include <cstddef>
#include <vector>

#include "uwblast/core/checkpoint.hpp"
#include "uwblast/core/vec3.hpp"

namespace uwb::dem {

/// The spring of a bond: the force on its first clump is F = k d + c v, with d and v the second
/// anchor's position and velocity relative to the first's. It breaks for good in the step where
/// |k d| exceeds break_force, and carries nothing from then on.
struct BondLaw {
  double stiffness = 0;    // k, N/m
  double damping = 0;      // c, N s/m
  double break_force = 0;  // N
};

struct BondSet {
  std::vector<int> a, b;           // the clumps; b < 0: anchored in the world
  std::vector<Vec3> arm_a, arm_b;  // anchors in the template frames of a and b (world if b < 0)
  std::vector<BondLaw> law;
  std::vector<char> broken;
  std::vector<double> t_break;  // s, when it broke; +inf while it holds
  std::vector<Vec3> force;      // on a in the last force pass, N

  std::size_t size() const { return a.size(); }
  std::size_t num_broken() const;
  /// Checkpoint of what evolves (the bonds themselves are the case's): broken, t_break, force.
  void save(checkpoint::Writer& w, const std::string& prefix) const;
  void load(const checkpoint::Reader& r, const std::string& prefix);
};

}  // namespace uwb::dem
