#pragma once
// The regions of space that the ranks of a distributed DEM own (System::distribute;
// docs/theory.md, "The DEM over ranks"): a block belongs to the rank whose region holds its
// centre. The regions are a bisection of the blocks weighted by their work, so that every rank's
// DEM steps cost the same.
#include <vector>

#include "uwblast/core/box.hpp"
#include "uwblast/parallel/comm.hpp"

namespace uwb::dem {

struct RankRegions {
  /// One box per rank. They tile space: [lo, hi) on each axis, the outer faces of the
  /// outermost boxes at +-infinity, so that a block flung past every box keeps an owner.
  std::vector<Box> boxes;
  /// The rank whose region holds x (-1: none, e.g. a NaN).
  int owner(const Vec3& x) const;
  /// Whether x lies within `range` of region r (the ghost test).
  bool near(int r, const Vec3& x, double range) const;
};

/// One region per rank for the blocks at `centres` with their `work` (every rank passes all of
/// them): par::bisect_points, each cut where the work splits in proportion to the ranks on its
/// two sides. No messages: the same input gives every rank the same regions.
RankRegions partition_blocks(int ranks, const std::vector<Vec3>& centres,
                             const std::vector<double>& work);

class System;
/// partition_blocks of s's blocks where they are now, weighed by what their steps cost
/// (System::work_per_clump); every rank must hold every block's position (System::synchronize).
/// Collective.
RankRegions block_partition(const System& s, const par::Comm& comm);
/// On more than one rank: s distributed by block_partition. Collective.
void split_by_blocks(System& s, const par::Comm& comm);
/// The busiest rank's share of s's work (System::work_per_clump) over the mean; 1 when s is
/// not distributed. Collective.
double work_imbalance(const System& s, const par::Comm& comm);
/// A distributed s whose work_imbalance is above `above` gets new regions (block_partition,
/// taken at its next step); returns whether it did. Call it where every rank holds every
/// block's position (after System::synchronize). Collective.
bool rebalance_blocks(System& s, const par::Comm& comm, double above);

}  // namespace uwb::dem
