// The ranks' regions of a distributed DEM: ownership by the block's centre, the ghost test, and
// the regions from a grid's decomposition or from the blocks' own partition.
#include "uwblast/dem/rank_regions.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "uwblast/core/error.hpp"
#include "uwblast/dem/system.hpp"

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

RankRegions partition_blocks(const par::Comm& comm, const std::vector<Vec3>& centres, double bin) {
  if (centres.empty() || !(bin > 0))
    throw Error("partition_blocks: needs blocks and a bin edge > 0");
  Vec3 lo = centres[0], hi = centres[0];
  for (const Vec3& x : centres)
    for (int a = 0; a < 3; ++a) lo[a] = std::min(lo[a], x[a]), hi[a] = std::max(hi[a], x[a]);
  std::array<int, 3> n{};
  for (int a = 0; a < 3; ++a) n[a] = std::max(1, int(std::ceil((hi[a] - lo[a]) / bin + 1e-9)));
  // At least one bin per rank along the longest axis, so that every rank can get a part.
  const int longest = int(std::max_element(n.begin(), n.end()) - n.begin());
  n[longest] = std::max(n[longest], comm.size());
  std::array<std::vector<double>, 3> nodes;
  for (int a = 0; a < 3; ++a) {
    const double h = std::max(hi[a] - lo[a], bin) / n[a];
    for (int i = 0; i <= n[a]; ++i) nodes[a].push_back(lo[a] + i * h);
  }
  const Grid bins(nodes[0], nodes[1], nodes[2]);
  const auto global = par::IndexBox::of_size(n[0], n[1], n[2]);
  const auto start = par::Decomposition::on_root(global, comm.size());
  std::vector<double> work;
  if (comm.root()) {
    // Every bin weighs a little (space without blocks still costs its cell lists), each block 1.
    work.assign(bins.cells(), 1e-3);
    for (const Vec3& x : centres)
      work[bins.index(bins.locate(0, x.x), bins.locate(1, x.y), bins.locate(2, x.z))] += 1;
  }
  return regions_of(bins, par::partition(comm, start, work, {1, 0}));
}

RankRegions block_partition(const System& s, const par::Comm& comm) {
  const auto d = s.equivalent_diameter();
  return partition_blocks(comm, s.position(), *std::max_element(d.begin(), d.end()));
}

void split_by_blocks(System& s, const par::Comm& comm) {
  if (comm.size() > 1) s.distribute(comm, block_partition(s, comm));
}

bool rebalance_blocks(System& s, const par::Comm& comm, double above) {
  if (!s.distributed() || !(above > 0)) return false;
  const double mean = double(s.num_clumps()) / comm.size();
  if (double(s.rank_share().owned_max) <= above * mean) return false;
  s.set_regions(block_partition(s, comm));
  return true;
}

}  // namespace uwb::dem
