// The ranks' regions of a distributed DEM: ownership by the block's centre, the ghost test, and
// the regions from a grid's decomposition or from the blocks' own partition.
#include "uwblast/dem/rank_regions.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "uwblast/core/error.hpp"
#include "uwblast/dem/system.hpp"
#include "uwblast/parallel/bisection.hpp"

namespace uwb::dem {

int RankRegions::owner(const Vec3& x) const {
  for (std::size_t r = 0; r < boxes.size(); ++r) {
    const Box& b = boxes[r];
    if (x.x >= b.lo.x && x.x < b.hi.x && x.y >= b.lo.y && x.y < b.hi.y && x.z >= b.lo.z &&
        x.z < b.hi.z)
      return static_cast<int>(r);
  }
  return -1;
}

bool RankRegions::near(int r, const Vec3& x, double range) const {
  const Box& b = boxes[r];
  for (int d = 0; d < 3; ++d)
    if (x[d] < b.lo[d] - range || x[d] >= b.hi[d] + range) return false;
  return true;
}

RankRegions regions_of(const Grid& g, const par::Decomposition& d) {
  constexpr double inf = std::numeric_limits<double>::infinity();
  RankRegions r;
  for (const par::IndexBox& b : d.boxes()) {
    Box box;
    for (int a = 0; a < 3; ++a) {
      box.lo[a] = b.lo[a] == 0 ? -inf : g.node(a, b.lo[a]);
      box.hi[a] = b.hi[a] == g.n(a) ? inf : g.node(a, b.hi[a]);
    }
    r.boxes.push_back(box);
  }
  return r;
}

RankRegions partition_blocks(int ranks, const std::vector<Vec3>& centres,
                             const std::vector<double>& work) {
  return {par::bisect_points(centres, work, ranks)};
}

RankRegions block_partition(const System& s, const par::Comm& comm) {
  return partition_blocks(comm.size(), s.position(), s.work_per_clump());
}

void split_by_blocks(System& s, const par::Comm& comm) {
  if (comm.size() > 1) s.distribute(comm, block_partition(s, comm));
}

double work_imbalance(const System& s, const par::Comm& comm) {
  if (!s.distributed()) return 1.0;
  const std::vector<double> w = s.work_per_clump();
  double own = 0;
  for (std::size_t c = 0; c < w.size(); ++c)
    if (s.owns(int(c))) own += w[c];
  return par::imbalance(comm, own);
}

bool rebalance_blocks(System& s, const par::Comm& comm, double above) {
  if (!s.distributed() || !(above > 0) || work_imbalance(s, comm) <= above) return false;
  s.set_regions(block_partition(s, comm));
  return true;
}

}  // namespace uwb::dem
