#pragma once
// The blasted rock of a field bench as flat-faced fragments: the broken zone cut into cuboids by
// successive planar joints (a guillotine partition), each fragment's size drawn from the
// fragment-size distribution. The fragments fill the zone exactly, face on face, as the blast
// leaves the rock before it moves (docs/theory.md, "Field-scale inputs").
#include <cstdint>
#include <vector>

#include "uwblast/core/box.hpp"
#include "uwblast/scenario/field/fragmentation.hpp"

namespace uwb::scenario::field {

struct Fragment {
  Vec3 centre;
  Vec3 edges;  // along x, y, z, m
  /// The sieve size: the middle edge (the square mesh a cuboid passes lies between its two
  /// smallest edges; the middle one is the usual measure).
  double sieve_size() const;
  double volume() const { return edges.x * edges.y * edges.z; }
};

/// Cuts `zone` until every fragment's sieve size is at most a size drawn for it from `rr`
/// truncated to [x_min, x_max]: a fragment is cut across its longest edge at a uniform fraction
/// in [0.3, 0.7] of it, never leaving a part thinner than x_min. Fragments come bottom layer
/// first (by centre z, then y, then x); the same seed gives the same fragments everywhere.
std::vector<Fragment> split_rock_mass(const Box& zone, const RosinRammler& rr, double x_min,
                                      double x_max, std::uint64_t seed);

/// The sieve size that `fraction` of the fragments' volume passes (linear between fragments).
double size_passing_by_volume(std::vector<Fragment> f, double fraction);

}  // namespace uwb::scenario::field
