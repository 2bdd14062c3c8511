// The ranks' regions of a distributed DEM: ownership by the block's centre, the ghost test, and
// the regions from the blocks' partition by their work.
#include "uwblast/dem/rank_regions.hpp"

#include "uwblast/dem/system.hpp"
#include "uwblast/parallel/bisection.hpp"
#include "uwblast/parallel/decomposition.hpp"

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

namespace {
// The busiest rank's share of the work w (every clump's, System::work_per_clump) over the mean.
double imbalance_of(const System& s, const std::vector<double>& w, const par::Comm& comm) {
  double own = 0;
  for (std::size_t c = 0; c < w.size(); ++c)
    if (s.owns(int(c))) own += w[c];
  return par::imbalance(comm, own);
}
}  // namespace

double work_imbalance(const System& s, const par::Comm& comm) {
  return s.distributed() ? imbalance_of(s, s.work_per_clump(), comm) : 1.0;
}

bool rebalance_blocks(System& s, const par::Comm& comm, double above) {
  if (!s.distributed() || !(above > 0)) return false;
  const std::vector<double> w = s.work_per_clump();  // one gather for the test and the cut
  if (imbalance_of(s, w, comm) <= above) return false;
  s.set_regions(partition_blocks(comm.size(), s.position(), w));
  return true;
}

}  // namespace uwb::dem
