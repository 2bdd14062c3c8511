// Flat-faced blocks in dem::System: bit-identical for 1 and 2 threads, the neighbour list kept
// through rotations (a spinning block), sleeping, the walls (a solid box, a cylinder shell),
// an exact restart from a checkpoint, and the refusal of mixed sphere/block systems.
#include <gtest/gtest.h>
#include <omp.h>

#include <filesystem>

#include "cube_heap.hpp"
#include "uwblast/core/checkpoint.hpp"
#include "uwblast/core/error.hpp"
#include "uwblast/core/log.hpp"
#include "uwblast/dem/fill.hpp"
#include "uwblast/dem/system.hpp"

using namespace uwb;
using namespace uwb::dem;

using test::bench;
using test::heap;
using test::kA;
using test::kR;

TEST(DemBlocks, BitIdenticalForOneAndTwoThreads) {
  std::vector<Vec3> x[2], w[2];
  for (int threads : {1, 2}) {
    omp_set_num_threads(threads);
    System s = heap();
    std::size_t seen = 0;  // contacts at every 100th step: the run must really collide
    for (int n = 0; n < 50; ++n) s.advance(100), seen += s.num_contacts();
    EXPECT_GT(seen, 300u);
    x[threads - 1] = s.position();
    w[threads - 1] = s.angular_velocity();
  }
  omp_set_num_threads(2);
  for (std::size_t c = 0; c < x[0].size(); ++c) {
    ASSERT_EQ(x[0][c].x, x[1][c].x) << c;
    ASSERT_EQ(x[0][c].z, x[1][c].z) << c;
    ASSERT_EQ(w[0][c].y, w[1][c].y) << c;
  }
}

TEST(DemBlocks, ASpinningBlockRebuildsItsListsAndHitsItsNeighbour) {
  // Two cubes side by side, 0.4 mm apart (within the 0.5 mm skin's reach only once turned): the
  // first spins about z, so its corners sweep towards the second without its centre moving.
  Params p;
  p.gravity = {};
  p.dt = 1e-6;
  System s = bench(p);
  const int t = s.add_template(Template::rounded_box("cube", kA, kR, 2100));
  s.add_clump(t, {0, 0, 0}, {}, {}, {0, 0, 50});
  s.add_clump(t, {kA + 0.4e-3, 0, 0});
  s.prepare();
  const long long before = s.rebuilds();
  bool hit = false;
  for (int n = 0; n < 20000 && !hit; ++n) {
    s.step();
    hit = norm(s.contact_force()[1]) > 0;
  }
  EXPECT_TRUE(hit);
  EXPECT_GT(s.rebuilds(), before);
  EXPECT_GT(s.velocity()[1].x, 0);  // pushed away by the corner
}

TEST(DemBlocks, AColumnFallsAsleepAndStaysPut) {
  Params p;
  p.dt = 1e-6;
  p.sleep_speed = 0.005;
  p.sleep_time = 0.005;
  System s = bench(p);
  s.add_wall(Wall::plane("floor", {}, {0, 0, 1}));
  const int t = s.add_template(Template::rounded_box("cube", kA, kR, 2100));
  for (int k = 0; k < 3; ++k) s.add_clump(t, {0, 0, kA / 2 + k * kA + 1e-5});
  s.advance(40000);
  EXPECT_EQ(s.num_asleep(), 3u);
  const std::vector<Vec3> x0 = s.position();
  s.advance(10000);
  for (int c = 0; c < 3; ++c) EXPECT_EQ(s.position()[c].z, x0[c].z);
  // A block dropped on the column wakes the top one.
  const int top = s.add_clump(t, {0, 0, 3.5 * kA + 1e-3}, {}, {0, 0, -0.5});
  s.advance(3000);
  EXPECT_LT(s.num_asleep(), 3u);
  EXPECT_LT(s.velocity()[top].z, 0.5);
}

TEST(DemBlocks, RestsOnASolidBoxAndInsideACylinderShell) {
  Params p;
  p.dt = 1e-6;
  System s = bench(p);
  s.add_wall(Wall::box("bench", {-0.02, -0.02, -0.02}, {0.02, 0.02, 0}, false));
  s.add_wall(Wall::cylinder("tube", {0.1, 0, 0}, {0, 0, 1}, 0.02, 0.05));
  s.add_wall(Wall::plane("floor", {0, 0, -0.001}, {0, 0, 1}));
  const int t = s.add_template(Template::rounded_box("cube", kA, kR, 2100));
  s.add_clump(t, {0, 0, kA / 2 + 1e-4});
  // Inside the tube, sliding towards its wall at 0.3 m/s.
  s.add_clump(t, {0.1, 0, kA / 2 - 0.001 + 1e-4}, {}, {0.3, 0, 0});
  s.advance(100000);
  EXPECT_NEAR(s.position()[0].z, kA / 2, 2e-6);
  const Vec3 in = s.position()[1] - Vec3{0.1, 0, 0};
  EXPECT_LT(std::hypot(in.x, in.y), 0.02 - kA / 2 + 1e-5);  // stopped by the inner surface
  EXPECT_GT(in.x, 0);
}

TEST(DemBlocks, ARestartFromACheckpointContinuesBitForBit) {
  const std::filesystem::path file =
      std::filesystem::temp_directory_path() / "uwblast_blocks_restart.h5";
  System whole = heap();
  whole.advance(4000);
  {
    System first = heap();
    first.advance(2000);
    checkpoint::Writer w(file);
    first.save(w, "dem/");
    w.commit();
  }
  System resumed = heap();
  resumed.load(checkpoint::Reader(file), "dem/");
  resumed.advance(2000);
  for (std::size_t c = 0; c < whole.num_clumps(); ++c) {
    ASSERT_EQ(whole.position()[c].z, resumed.position()[c].z) << c;
    ASSERT_EQ(whole.angular_velocity()[c].x, resumed.angular_velocity()[c].x) << c;
  }
  std::filesystem::remove(file);
}

TEST(DemBlocks, SpheresAndBlocksInOneSystemAreRefused) {
  System s = bench({});
  s.add_clump(s.add_template(Template::rounded_box("cube", kA, kR, 2100)), {});
  s.add_clump(s.add_template(Template::sphere("ball", 2e-3, 2100)), {0.02, 0, 0});
  EXPECT_THROW(s.step(), Error);
}

TEST(DemBlocks, TheBlockHasTheSolidCubesMassAndVolume) {
  const Template t = Template::rounded_box("cube", kA, kR, 2100);
  EXPECT_DOUBLE_EQ(t.volume, kA * kA * kA);
  EXPECT_DOUBLE_EQ(t.mass, 2100 * kA * kA * kA);
  EXPECT_DOUBLE_EQ(t.inertia[0], t.mass * kA * kA / 6);
  EXPECT_NEAR(bounding_radius(t), std::sqrt(3.0) * (kA / 2 - kR) + kR, 1e-15);
  EXPECT_THROW(Template::rounded_box("cube", kA, 0.6 * kA, 2100), Error);
}
