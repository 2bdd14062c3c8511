#pragma once
// The regions of space that the ranks of a distributed DEM own (System::distribute;
// docs/theory.md, "The DEM over ranks"): a block belongs to the rank whose region holds its
// centre. The regions come from the fluid's decomposition (co-located, so the coupling stays on
// the rank) or from a partition of the blocks' own bounding box weighted by their count.
#include <vector>

#include "uwblast/core/box.hpp"
#include "uwblast/core/grid.hpp"
#include "uwblast/parallel/comm.hpp"
#include "uwblast/parallel/decomposition.hpp"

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

/// The regions of a decomposition of grid `g`: each rank's box of cells in coordinates, the
/// faces on the grid's boundary pushed to infinity.
RankRegions regions_of(const Grid& g, const par::Decomposition& d);

/// Regions for the blocks at `centres` (every rank passes all of them) on `comm`'s ranks: Zoltan's
/// recursive coordinate bisection (par::partition) of a grid of bins of edge `bin` over their
/// bounding box, each bin weighted by its blocks. Collective.
RankRegions partition_blocks(const par::Comm& comm, const std::vector<Vec3>& centres, double bin);

class System;
/// partition_blocks of s's blocks where they are now (bins of the largest block's equivalent
/// diameter); every rank must hold every block's position (System::synchronize). Collective.
RankRegions block_partition(const System& s, const par::Comm& comm);
/// On more than one rank: s distributed by block_partition. Collective.
void split_by_blocks(System& s, const par::Comm& comm);
/// A distributed s whose busiest rank owns more than `above` x the mean of the blocks gets new
/// regions (block_partition, taken at its next step); returns whether it did. Call it where
/// every rank holds every block's position (after System::synchronize). Collective.
bool rebalance_blocks(System& s, const par::Comm& comm, double above);

}  // namespace uwb::dem
