#pragma once
// The decomposition of a structured grid over the ranks: one box of cells per rank, found by
// recursive coordinate bisection (Zoltan's RCB) on tiles of cells weighted by their work, so
// that a pile of blocks in a corner of a large water domain gets small boxes and the open water
// large ones. Rectilinear cuts keep every part a box, which hypre's Struct interface and the
// halo exchange need.
#include <vector>

#include "uwblast/parallel/comm.hpp"
#include "uwblast/parallel/index_box.hpp"

namespace uwb::par {

class Decomposition {
 public:
  /// Rank 0 owns the whole grid, the others nothing: where a run starts before it partitions.
  static Decomposition on_root(const IndexBox& global, int ranks);
  Decomposition(IndexBox global, std::vector<IndexBox> boxes);

  const IndexBox& global() const { return global_; }
  int ranks() const { return int(boxes_.size()); }
  const IndexBox& box(int rank) const { return boxes_[rank]; }
  const std::vector<IndexBox>& boxes() const { return boxes_; }
  /// The rank owning cell (i, j, k) of the global grid; -1 outside it.
  int owner(int i, int j, int k) const;

 private:
  IndexBox global_;
  std::vector<IndexBox> boxes_;
};

struct PartitionOptions {
  int tile = 0;   // edge of the cubic tiles the cuts run between, in cells; 0: from the grid size
  int parts = 0;  // boxes to cut; 0: one per rank of the communicator (a run's decomposition);
                  // more: a plan for a larger machine (docs/performance.md's halo sizes)
  bool columns = false;  // cut along x and y only: every box spans the grid's height
  int criteria = 1;      // weights per cell, balanced each on its own (the phases of a step that
                         // wait for each other: the fluid's cells, the DEM's blocks)
};

/// A new decomposition of `current.global()` into one box per rank of `comm` (or
/// `options.parts` boxes) with about equal work. Every rank passes the work of the cells it owns in
/// `current` (its box, x fastest, `options.criteria` values a cell; an empty vector: one unit per
/// cell). Collective. A rank count
/// above the tile count, or a weight distribution that leaves a rank no tile, is an Error that says
/// so.
Decomposition partition(const Comm& comm, const Decomposition& current,
                        const std::vector<double>& own_cell_work, PartitionOptions options = {});

/// The largest rank's work over the mean (1 = perfect balance), from every rank's own work.
double imbalance(const Comm& comm, double own_work);

}  // namespace uwb::par
