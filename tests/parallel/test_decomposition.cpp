// The decomposition over the ranks of this run (CTest runs it on 1, 2, 3 and 4 ranks).
#include <gtest/gtest.h>

#include <cmath>

#include "uwblast/core/error.hpp"
#include "uwblast/parallel/decomposition.hpp"
#include "uwblast/parallel/transfer.hpp"

using namespace uwb;
using namespace uwb::par;

namespace {

// Every cell of the grid is owned by exactly one rank.
void expect_tiles_the_grid(const Decomposition& d) {
  const IndexBox& g = d.global();
  std::size_t sum = 0;
  for (auto& b : d.boxes()) {
    EXPECT_FALSE(b.empty());
    EXPECT_EQ(b.intersect(g), b) << b.str();
    sum += b.cells();
  }
  EXPECT_EQ(sum, g.cells());
  for (int r = 0; r < d.ranks(); ++r)
    for (int q = r + 1; q < d.ranks(); ++q)
      EXPECT_TRUE(d.box(r).intersect(d.box(q)).empty()) << d.box(r).str() << d.box(q).str();
}

// A pile of blocks in a corner of the 48 x 24 x 20 grid: work 20 per cell there (cells and
// contacts), 1 in the open water. Fine enough for the plane-by-plane cuts to balance it.
double pile_work(int i, int j, int k) {
  return i < 16 && j < 10 && k < 8 ? 20.0 : 1.0;
}

std::vector<double> work_of(const IndexBox& b, double (*w)(int, int, int)) {
  std::vector<double> v(b.cells());
  for (int k = b.lo[2]; k < b.hi[2]; ++k)
    for (int j = b.lo[1]; j < b.hi[1]; ++j)
      for (int i = b.lo[0]; i < b.hi[0]; ++i) v[b.offset(i, j, k)] = w(i, j, k);
  return v;
}

double sum(const std::vector<double>& v) {
  double s = 0;
  for (double x : v) s += x;
  return s;
}

}  // namespace

TEST(Partition, TilesAGridTheRankCountDoesNotDivide) {
  const Comm c = Comm::world();
  const IndexBox g = IndexBox::of_size(23, 17, 11);
  const Decomposition d = partition(c, Decomposition::on_root(g, c.size()), {});
  ASSERT_EQ(d.ranks(), c.size());
  expect_tiles_the_grid(d);
  // Equal cells, up to the planes of whole cells the cuts fall between: on 4 ranks 23 x 17
  // planes split 11 | 12 and 8 | 9, (12 / 11.5) (9 / 8.5) = 1.105 of the mean at worst.
  EXPECT_LT(imbalance(c, double(d.box(c.rank()).cells())), 1.11);
  EXPECT_EQ(d.owner(0, 0, 0) >= 0, true);
  EXPECT_EQ(d.owner(23, 0, 0), -1);
}

TEST(Partition, BalancesWorkNotVolume) {
  const Comm c = Comm::world();
  const IndexBox g = IndexBox::of_size(48, 24, 20);
  const Decomposition d = partition(c, Decomposition::on_root(g, c.size()), {});
  const Decomposition w = partition(c, Decomposition::on_root(g, c.size()),
                                    c.root() ? work_of(g, pile_work) : std::vector<double>{}, {});
  expect_tiles_the_grid(w);
  const double by_volume = imbalance(c, sum(work_of(d.box(c.rank()), pile_work)));
  const double by_work = imbalance(c, sum(work_of(w.box(c.rank()), pile_work)));
  EXPECT_LT(by_work, 1.1);
  if (c.size() > 1) {
    EXPECT_GT(by_volume, 1.4);  // the equal-volume split leaves the pile to one rank
    // The rank with the pile's corner holds a small box.
    EXPECT_LT(w.box(w.owner(0, 0, 0)).cells(), g.cells() / c.size());
  }
}

TEST(Partition, FollowsThePileWhenItMoves) {
  const Comm c = Comm::world();
  const IndexBox g = IndexBox::of_size(48, 24, 20);
  const Decomposition first =
      partition(c, Decomposition::on_root(g, c.size()),
                c.root() ? work_of(g, pile_work) : std::vector<double>{}, {});
  // The pile moved to the far corner: each rank passes the work of its own box.
  auto moved = [](int i, int j, int k) { return pile_work(47 - i, 23 - j, 19 - k); };
  const Decomposition again = partition(c, first, work_of(first.box(c.rank()), +moved), {});
  expect_tiles_the_grid(again);
  EXPECT_LT(imbalance(c, sum(work_of(again.box(c.rank()), +moved))), 1.1);
}

// Two criteria, balanced each: the cells (the fluid's stages) and the blocks (the DEM's steps),
// which wait for each other. A bench along y at low x: cut by the sum of the two, the rank of
// the bench gets few cells; cut by each, the cuts go across the bench (in y) and share both.
TEST(Partition, BalancesEachCriterionOnItsOwn) {
  const Comm c = Comm::world();
  if (c.size() < 2) GTEST_SKIP() << "needs 2 ranks";
  const IndexBox g = IndexBox::of_size(48, 24, 20);
  auto blocks = [](int i, int, int k) { return i < 16 && k < 8 ? 19.0 : 0.0; };
  std::vector<double> sum_of_both, each;
  if (c.root())
    for (int k = 0; k < 20; ++k)
      for (int j = 0; j < 24; ++j)
        for (int i = 0; i < 48; ++i)
          sum_of_both.push_back(1 + blocks(i, j, k)), each.push_back(1),
              each.push_back(blocks(i, j, k));
  PartitionOptions two;
  two.criteria = 2;
  const Decomposition s = partition(c, Decomposition::on_root(g, c.size()), sum_of_both);
  const Decomposition e = partition(c, Decomposition::on_root(g, c.size()), each, two);
  expect_tiles_the_grid(e);
  auto shares = [&](const Decomposition& d) {
    const IndexBox& b = d.box(c.rank());
    double n = 0;
    for (int k = b.lo[2]; k < b.hi[2]; ++k)
      for (int j = b.lo[1]; j < b.hi[1]; ++j)
        for (int i = b.lo[0]; i < b.hi[0]; ++i) n += blocks(i, j, k);
    return std::pair{imbalance(c, double(b.cells())), imbalance(c, n)};
  };
  const auto [s_cells, s_blocks] = shares(s);
  const auto [e_cells, e_blocks] = shares(e);
  EXPECT_LT(e_cells, 1.1);
  EXPECT_LT(e_blocks, 1.1);
  EXPECT_GT(std::max(s_cells, s_blocks), 1.3) << s_cells << " " << s_blocks;
}

TEST(Partition, TooManyRanksSaySo) {
  const Comm c = Comm::world();
  if (c.size() < 2) GTEST_SKIP() << "needs 2 ranks";
  const IndexBox g = IndexBox::of_size(c.size() - 1, 1, 1);
  try {
    partition(c, Decomposition::on_root(g, c.size()), {});
    ADD_FAILURE() << "no error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("at most"), std::string::npos) << e.what();
  }
}

TEST(Partition, TilesCoarsenTheCuts) {
  const Comm c = Comm::world();
  const IndexBox g = IndexBox::of_size(32, 24, 16);
  const Decomposition d = partition(c, Decomposition::on_root(g, c.size()), {}, {4});
  expect_tiles_the_grid(d);
  for (auto& b : d.boxes())
    for (int a = 0; a < 3; ++a) EXPECT_EQ(b.lo[a] % 4, 0) << b.str();
}

TEST(Partition, PlansMoreBoxesThanRanks) {
  const Comm c = Comm::world();
  const IndexBox g = IndexBox::of_size(48, 24, 20);
  PartitionOptions o;
  o.parts = 7;
  const Decomposition d = partition(c, Decomposition::on_root(g, c.size()), {}, o);
  ASSERT_EQ(d.ranks(), 7);
  expect_tiles_the_grid(d);
}

namespace {
double code(int i, int j, int k) {
  return i + 1000.0 * j + 1e6 * k;
}
}  // namespace

TEST(Halo, GhostsHoldTheirOwnersValues) {
  const Comm c = Comm::world();
  const IndexBox g = IndexBox::of_size(19, 13, 9);
  const Decomposition d = partition(c, Decomposition::on_root(g, c.size()), {});
  for (int ghost : {1, 2}) {
    const Halo h(c, d, ghost);
    const IndexBox& s = h.stored();
    std::vector<double> a(s.cells() * 2, -1.0);  // two components per cell
    const IndexBox& o = h.owned();
    for (int k = o.lo[2]; k < o.hi[2]; ++k)
      for (int j = o.lo[1]; j < o.hi[1]; ++j)
        for (int i = o.lo[0]; i < o.hi[0]; ++i)
          a[2 * s.offset(i, j, k)] = code(i, j, k), a[2 * s.offset(i, j, k) + 1] = -code(i, j, k);
    h.exchange(a, 2);
    int wrong = 0;
    for (int k = s.lo[2]; k < s.hi[2]; ++k)
      for (int j = s.lo[1]; j < s.hi[1]; ++j)
        for (int i = s.lo[0]; i < s.hi[0]; ++i)
          wrong += a[2 * s.offset(i, j, k)] != code(i, j, k) ||
                   a[2 * s.offset(i, j, k) + 1] != -code(i, j, k);
    EXPECT_EQ(wrong, 0) << "ghost " << ghost;
    if (c.size() > 1) {
      EXPECT_GT(h.transfer().cells_received(), 0u);
    }
  }
}

TEST(FaceHalo, GhostFacesHoldTheirOwnersValues) {
  // The faces normal to each axis: a rank owns its cells' low faces (and the grid's last face
  // where its box ends there); after the exchange every stored face holds its owner's value.
  const Comm c = Comm::world();
  const IndexBox g = IndexBox::of_size(19, 13, 9);
  const Decomposition d = partition(c, Decomposition::on_root(g, c.size()), {});
  const IndexBox& own = d.box(c.rank());
  for (int axis = 0; axis < 3; ++axis) {
    const FaceHalo h(c, d, 2, axis);
    const IndexBox& s = h.stored();
    std::vector<double> a(s.cells(), -1.0);
    IndexBox owned = own;
    if (owned.hi[axis] == g.hi[axis]) owned.hi[axis] += 1;
    for (int k = owned.lo[2]; k < owned.hi[2]; ++k)
      for (int j = owned.lo[1]; j < owned.hi[1]; ++j)
        for (int i = owned.lo[0]; i < owned.hi[0]; ++i) a[s.offset(i, j, k)] = code(i, j, k);
    h.exchange(a);
    int wrong = 0;
    for (int k = s.lo[2]; k < s.hi[2]; ++k)
      for (int j = s.lo[1]; j < s.hi[1]; ++j)
        for (int i = s.lo[0]; i < s.hi[0]; ++i) wrong += a[s.offset(i, j, k)] != code(i, j, k);
    EXPECT_EQ(wrong, 0) << "axis " << axis;
    // The stored faces: the cells grown by 2 (clipped), one more along the axis.
    const IndexBox cells = own.grown(2, g);
    EXPECT_EQ(s.n(axis), cells.n(axis) + 1);
    EXPECT_EQ(s.n((axis + 1) % 3), cells.n((axis + 1) % 3));
  }
}

TEST(Redistribute, MovesTheFieldToTheNewBoxes) {
  const Comm c = Comm::world();
  const IndexBox g = IndexBox::of_size(48, 24, 20);
  const Decomposition a = partition(c, Decomposition::on_root(g, c.size()), {});
  const Decomposition b = partition(c, a, work_of(a.box(c.rank()), pile_work), {});
  const IndexBox& from = a.box(c.rank());
  std::vector<double> f(from.cells());
  for (int k = from.lo[2]; k < from.hi[2]; ++k)
    for (int j = from.lo[1]; j < from.hi[1]; ++j)
      for (int i = from.lo[0]; i < from.hi[0]; ++i) f[from.offset(i, j, k)] = code(i, j, k);
  const std::vector<double> moved = redistribute(c, a, b, f);
  const IndexBox& to = b.box(c.rank());
  ASSERT_EQ(moved.size(), to.cells());
  int wrong = 0;
  for (int k = to.lo[2]; k < to.hi[2]; ++k)
    for (int j = to.lo[1]; j < to.hi[1]; ++j)
      for (int i = to.lo[0]; i < to.hi[0]; ++i) wrong += moved[to.offset(i, j, k)] != code(i, j, k);
  EXPECT_EQ(wrong, 0);
}
