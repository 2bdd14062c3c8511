// The DEM over MPI ranks (System::distribute), run on 1 to 4 ranks (dem.ranks_np*): each rank
// also runs the same system alone, and the distributed run must give its bits, for a heap of
// flying cubes that cross the ranks' boundaries, through a re-partition that hands every block
// to another rank, and for a resting stack on an incline whose springs and sleep states travel
// with its blocks.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <limits>

#include "cube_heap.hpp"
#include "uwblast/core/checkpoint.hpp"
#include "uwblast/core/log.hpp"
#include "uwblast/dem/fill.hpp"
#include "uwblast/dem/system.hpp"

using namespace uwb;
using namespace uwb::dem;

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
using test::bench;
using test::heap;
using test::kA;
using test::kR;

/// Slabs along `axis` between lo and hi, one per rank; reversed: the last rank's first.
RankRegions slabs(int ranks, int axis, double lo, double hi, bool reversed = false) {
  RankRegions r;
  for (int k = 0; k < ranks; ++k) {
    Box b{{-kInf, -kInf, -kInf}, {kInf, kInf, kInf}};
    if (k > 0) b.lo[axis] = lo + (hi - lo) * k / ranks;
    if (k < ranks - 1) b.hi[axis] = lo + (hi - lo) * (k + 1) / ranks;
    r.boxes.push_back(b);
  }
  if (reversed) std::reverse(r.boxes.begin(), r.boxes.end());
  return r;
}

/// Every clump's state of the distributed run equals the serial run's, bit for bit.
void expect_same_bits(System& ranks, const System& one) {
  ranks.synchronize();
  ASSERT_EQ(ranks.num_clumps(), one.num_clumps());
  for (std::size_t c = 0; c < one.num_clumps(); ++c)
    for (int d = 0; d < 3; ++d) {
      ASSERT_EQ(ranks.position()[c][d], one.position()[c][d]) << "clump " << c << " axis " << d;
      ASSERT_EQ(ranks.velocity()[c][d], one.velocity()[c][d]) << "clump " << c;
      ASSERT_EQ(ranks.angular_velocity()[c][d], one.angular_velocity()[c][d]) << "clump " << c;
    }
  EXPECT_EQ(ranks.num_asleep(), one.num_asleep());
}

}  // namespace

TEST(DemRanks, AFlyingHeapGivesTheBitsOfOneRank) {
  const par::Comm world = par::Comm::world();
  System one = heap(), ranks = heap();
  ranks.distribute(world, slabs(world.size(), 0, 0, 0.1));
  std::size_t owned_max = 0;
  for (int n = 0; n < 40; ++n) {
    one.advance(100), ranks.advance(100);
    owned_max = std::max(owned_max, ranks.num_owned());
  }
  expect_same_bits(ranks, one);
  EXPECT_EQ(ranks.num_contacts(), one.num_contacts());
  const Energies e1 = one.energies(), en = ranks.energies();
  EXPECT_NEAR(en.total(), e1.total(), 1e-12 * std::abs(e1.total()));
  EXPECT_NEAR(en.dissipated, e1.dissipated, 1e-9 * std::abs(e1.total()));
  EXPECT_EQ(world.sum(static_cast<long long>(ranks.num_owned())), 300);
  if (world.size() > 1) {
    EXPECT_GT(world.sum(ranks.migrations()), 10);  // blocks really crossed
    EXPECT_GT(ranks.num_ghosts(), 0u);
    EXPECT_LT(owned_max, 300u);
  }
}

TEST(DemRanks, ARepartitionHandsEveryBlockOnWithItsState) {
  const par::Comm world = par::Comm::world();
  System one = heap(), ranks = heap();
  ranks.distribute(world, slabs(world.size(), 0, 0, 0.1));
  one.advance(1500), ranks.advance(1500);
  ranks.set_regions(slabs(world.size(), 0, 0, 0.1, true));
  one.advance(1500), ranks.advance(1500);
  expect_same_bits(ranks, one);
}

/// Eight cubes, 2 x 2 x 2 on a floor, gravity tilted 20 degrees from the normal (below the
/// friction angle atan 0.5 = 26.6): they rest by their tangential springs (and, with
/// sleep_speed > 0, fall asleep). Then the boundary between the ranks is moved across the
/// stack, so that every block goes to another rank (with one rank: nothing moves); lost springs
/// or sleep states would let it slip.
void stack_on_incline(double sleep_speed) {
  const par::Comm world = par::Comm::world();
  // 50 mm cubes: the step (and the contact time) 5 times the 10 mm block's, so that 0.1 s takes
  // 10 000 steps (each one a few collectives: cheap on 3 and 4 oversubscribed ranks).
  constexpr double edge = 0.05, rounding = 2.5e-3;
  Params p;
  p.dt = 1e-5;
  const double tilt = 20 * M_PI / 180;
  p.gravity = {9.81 * std::sin(tilt), 0, -9.81 * std::cos(tilt)};
  p.sleep_speed = sleep_speed;
  p.sleep_time = 0.01;
  auto build = [&] {
    System s = bench(p);
    s.add_wall(Wall::plane("floor", {}, {0, 0, 1}));
    LatticeFill f;
    f.template_index = s.add_template(Template::rounded_box("cube", edge, rounding, 2100));
    f.first_centre = {edge / 2, edge / 2, edge / 2 + 1e-5};
    f.spacing = {edge + 1e-5, edge + 1e-5, edge + 1e-5};
    f.count = {2, 2, 2};
    lattice_fill(s, f);
    return s;
  };
  System one = build(), ranks = build();
  // The first boundary at x = edge, between the stack's two columns; after, rank r + 1 takes
  // rank r's region (mod the rank count).
  const int np = world.size();
  const RankRegions before = slabs(np, 0, 0, edge * np);
  RankRegions after = before;
  for (int r = 0; r < np; ++r) after.boxes[(r + 1) % np] = before.boxes[r];
  ranks.distribute(world, before);
  one.advance(5000), ranks.advance(5000);  // 0.05 s: settled (and asleep, if it may)
  ranks.synchronize();
  const std::vector<Vec3> x0 = ranks.position();
  const std::size_t asleep0 = ranks.num_asleep();
  ranks.set_regions(after);
  const long long rest = 10000;  // 0.1 s
  one.advance(rest), ranks.advance(rest);
  expect_same_bits(ranks, one);
  double drift = 0;
  for (std::size_t c = 0; c < x0.size(); ++c)
    drift = std::max(drift, norm(ranks.position()[c] - x0[c]));
  EXPECT_LT(drift, 1e-4);  // m: the 0.1 mm (in 0.1 s)
  if (sleep_speed > 0) {
    EXPECT_GT(asleep0, 0u);
    EXPECT_GE(ranks.num_asleep(), asleep0);
  }
  EXPECT_EQ(world.sum(ranks.migrations()), np > 1 ? 8 : 0);
}

TEST(DemRanks, AStackOnAnInclineStaysAtRestAcrossARepartition) {
  stack_on_incline(0);
}

TEST(DemRanks, ASleepingStackOnAnInclineStaysAsleepAcrossARepartition) {
  stack_on_incline(0.002);
}

TEST(DemRanks, ResumesFromItsRanksCheckpointsBitForBit) {
  const par::Comm world = par::Comm::world();
  const auto file =
      std::filesystem::temp_directory_path() / ("uwb_dem_ranks_" + std::to_string(world.size()) +
                                                "_" + std::to_string(world.rank()) + ".h5");
  System ran = heap();
  ran.distribute(world, slabs(world.size(), 0, 0, 0.1));
  ran.advance(1500);
  {
    checkpoint::Writer w(file);
    ran.save(w, "dem/");
    w.commit();
  }
  ran.advance(1500);
  System resumed = heap();
  resumed.distribute(world, slabs(world.size(), 0, 0, 0.1));
  resumed.prepare();
  resumed.load(checkpoint::Reader(file), "dem/");
  resumed.advance(1500);
  ran.synchronize();
  expect_same_bits(resumed, ran);
  EXPECT_EQ(resumed.migrations(), ran.migrations());
  std::filesystem::remove(file);
}

TEST(DemRanks, ARebalanceSharesOutTheBlocksOfABusyRank) {
  // Every block starts on the last rank (the others' regions lie beyond the box); a rebalance
  // shares them out by their positions, and the run goes on with one rank's bits.
  const par::Comm world = par::Comm::world();
  System one = heap(), ranks = heap();
  ranks.distribute(world, slabs(world.size(), 0, -1, -0.5));
  one.advance(500), ranks.advance(500);
  EXPECT_EQ(ranks.rank_share().owned_max, 300);
  ranks.synchronize();
  EXPECT_EQ(rebalance_blocks(ranks, world, 1.25), world.size() > 1);
  EXPECT_FALSE(rebalance_blocks(ranks, world, 1e9));  // never above a billion times the mean
  one.advance(1000), ranks.advance(1000);
  if (world.size() > 1) {
    const auto share = ranks.rank_share();
    EXPECT_LE(double(share.owned_max), 1.25 * 300.0 / world.size());
    EXPECT_GE(share.migrations, 300 - share.owned_max);
  }
  expect_same_bits(ranks, one);
}

TEST(DemRanks, TheRegionsShareTheWorkNotTheCount) {
  // A face-to-face stack of 72 cubes (24 columns of 3) beside 72 cubes lying apart in a row on
  // the floor: a stacked cube's step costs its pairs, a lone one only its floor. Regions cut by
  // the work give each rank the same work, to a column of the stack (3 cubes, about 3 % of it);
  // by the count the stack's ranks carry more. Either way the run keeps one rank's bits.
  const par::Comm world = par::Comm::world();
  const int np = world.size();
  Params p;
  p.dt = 1e-6;
  auto build = [&] {
    System s = bench(p);
    s.add_wall(Wall::plane("floor", {}, {0, 0, 1}));
    const int t = s.add_template(Template::rounded_box("cube", kA, kR, 2100));
    LatticeFill stack;
    stack.template_index = t;
    stack.first_centre = {kA / 2, kA / 2, kA / 2};
    stack.spacing = {kA, kA, kA};
    stack.count = {24, 1, 3};
    lattice_fill(s, stack);
    LatticeFill apart = stack;
    apart.first_centre = {0.3, kA / 2, kA / 2};
    apart.spacing = {3 * kA, kA, kA};
    apart.count = {72, 1, 1};
    lattice_fill(s, apart);
    return s;
  };
  System one = build(), ranks = build();
  split_by_blocks(ranks, world);
  one.advance(300), ranks.advance(300);
  ranks.synchronize();
  const std::vector<double> w = ranks.work_per_clump();
  ASSERT_EQ(w.size(), 144u);
  double stacked = 0, lone = 0;  // their mean work
  for (std::size_t c = 0; c < 72; ++c) stacked += w[c] / 72, lone += w[c + 72] / 72;
  EXPECT_GT(stacked, 1.4 * lone);
  auto spread = [&](const RankRegions& r) {  // the busiest region's work over the mean
    std::vector<double> sum(np, 0.0);
    double total = 0;
    for (std::size_t c = 0; c < w.size(); ++c) sum[r.owner(ranks.position()[c])] += w[c];
    for (double v : sum) total += v;
    return *std::max_element(sum.begin(), sum.end()) / (total / np);
  };
  const RankRegions by_work = block_partition(ranks, world);
  const RankRegions by_count =
      partition_blocks(np, ranks.position(), std::vector<double>(w.size(), 1.0));
  EXPECT_LT(spread(by_work), 1.08);  // 1.003, 1.010, 1.068 on 2, 3, 4 ranks
  if (np > 1) {
    EXPECT_GT(spread(by_count), spread(by_work) + 0.15);  // 1.19, 1.22, 1.24
    ranks.set_regions(by_work);
  }
  one.advance(300), ranks.advance(300);
  expect_same_bits(ranks, one);
  EXPECT_LT(work_imbalance(ranks, world), 1.08);
}
