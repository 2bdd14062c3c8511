// Sleeping clumps: a resting stack falls asleep and stays where the awake run puts it; an impact,
// a change of the external force or a wall switch wakes the sleepers; the run stays
// bit-identical for any thread count; moving walls are refused.
#include <gtest/gtest.h>
#include <omp.h>

#include <algorithm>
#include <cmath>

#include "uwblast/core/error.hpp"
#include "uwblast/dem/fill.hpp"
#include "uwblast/dem/system.hpp"

using namespace uwb;
using namespace uwb::dem;

namespace {

constexpr double kBlock = 0.01;  // the bench block: 10 mm cube of 8 spheres

Params sleepy(double sleep_speed) {
  Params p;
  p.dt = 1e-6;
  p.sleep_speed = sleep_speed;
  p.sleep_time = 0.005;
  return p;
}

/// An nx x ny x nz stack of bench blocks, 0.2 mm above the floor of a bin.
System stack(Params p, int nx = 3, int ny = 3, int nz = 2) {
  System s(p);
  s.add_material({"concrete", 2.12e10, 0.25});
  s.set_interaction(0, 0, {0.12, 0.5, 0.01});
  s.add_wall(
      Wall::box("bin", {-0.02, -0.02, 0}, {nx * kBlock + 0.02, ny * kBlock + 0.02, 0.1}, true));
  LatticeFill f;
  f.template_index = s.add_template(Template::cube_block("c", kBlock, 2100, 2.5e-3, 2.5e-3));
  f.first_centre = {0.5 * kBlock, 0.5 * kBlock, 0.5 * kBlock + 2e-4};
  f.spacing = {kBlock, kBlock, kBlock};
  f.count = {nx, ny, nz};
  lattice_fill(s, f);
  return s;
}

double max_speed(const System& s) {
  double v = 0;
  for (auto& u : s.velocity()) v = std::max(v, norm(u));
  return v;
}

}  // namespace

TEST(DemSleep, AStackAtRestSleepsWhereTheAwakeRunRests) {
  System awake = stack(sleepy(0)), asleep = stack(sleepy(0.005));
  awake.advance(40000);
  asleep.advance(40000);
  EXPECT_EQ(awake.num_asleep(), 0u);
  EXPECT_EQ(asleep.num_asleep(), asleep.num_clumps());
  EXPECT_LT(max_speed(awake), 0.005);
  EXPECT_EQ(max_speed(asleep), 0.0);
  for (std::size_t c = 0; c < awake.num_clumps(); ++c)
    EXPECT_LT(norm(awake.position()[c] - asleep.position()[c]), 2e-6) << c;  // 0.2 % of a block
}

TEST(DemSleep, AnImpactWakesTheSleepersItTouches) {
  // A sphere dropped on the sleeping stack at 1 m/s leaves it as it leaves the awake stack (to
  // 1 % of the impact speed: the rebound is small, most of the energy goes into the stack), and
  // the blocks it hits move again.
  auto drop = [](double sleep_speed, std::size_t* woke) {
    System s = stack(sleepy(sleep_speed));
    s.advance(40000);
    const std::size_t before = s.num_asleep();
    const int t = s.add_template(Template::sphere("ball", 2.5e-3, 7800));
    const int ball = s.add_clump(t, {0.015, 0.015, 0.0228}, {}, {0, 0, -1});
    s.advance(3000);
    if (woke) *woke = before - s.num_asleep();
    return s.velocity()[ball];
  };
  std::size_t woke = 0;
  const Vec3 v_awake = drop(0, nullptr), v_sleep = drop(0.005, &woke);
  EXPECT_GT(v_awake.z, 0.02);  // it rebounds
  EXPECT_NEAR(v_sleep.z, v_awake.z, 0.01 * 1.0);
  EXPECT_GE(woke, 1u);
}

TEST(DemSleep, AChangeOfTheExternalForceWakes) {
  System s = stack(sleepy(0.005));
  s.advance(40000);
  ASSERT_EQ(s.num_asleep(), s.num_clumps());
  const int top = int(s.num_clumps()) - 1;
  const double weight = s.mass()[top] * 9.81;
  s.external_force()[top] = {0.01 * weight, 0, 0};  // below wake_force: stays asleep
  s.advance(100);
  EXPECT_EQ(s.num_asleep(), s.num_clumps());
  s.external_force()[top] = {2 * weight, 0, 0};  // beyond friction: it slides off
  const Vec3 x0 = s.position()[top];
  s.advance(5000);
  EXPECT_FALSE(s.asleep()[top]);
  EXPECT_GT(s.position()[top].x - x0.x, 1e-4);
}

TEST(DemSleep, AWallSwitchingOffWakesEveryone) {
  Params p = sleepy(0.005);
  System s(p);
  s.add_material({"concrete", 2.12e10, 0.25});
  Wall floor = Wall::plane("floor", {0, 0, 0}, {0, 0, 1});
  floor.t_off = 0.03;
  s.add_wall(floor);
  s.add_wall(Wall::plane("below", {0, 0, -0.005}, {0, 0, 1}));
  const int c = s.add_clump(s.add_template(Template::sphere("b", 2.5e-3, 2100)), {0, 0, 2.6e-3});
  s.advance(29000);
  ASSERT_TRUE(s.asleep()[c]);
  s.advance(50000);  // the floor is gone at 30 ms: the sphere falls to the lower one
  EXPECT_LT(s.position()[c].z, -0.002);
}

TEST(DemSleep, BitIdenticalForAnyThreadCount) {
  // 8 x 8 x 2 blocks (1024 spheres: the pair loop runs in parallel) settle and sleep, then a
  // ball wakes some of them.
  auto run = [](int threads) {
    omp_set_num_threads(threads);
    System s = stack(sleepy(0.005), 8, 8, 2);
    s.advance(20000);
    const int t = s.add_template(Template::sphere("ball", 2.5e-3, 7800));
    s.add_clump(t, {0.033, 0.041, 0.023}, {}, {0.3, 0, -1});
    s.advance(3000);
    EXPECT_GT(s.num_asleep(), 0u);
    EXPECT_LT(s.num_asleep(), s.num_clumps() - 1);
    auto x = s.position();
    x.insert(x.end(), s.velocity().begin(), s.velocity().end());
    return x;
  };
  const auto a = run(1), b = run(2);
  for (std::size_t i = 0; i < a.size(); ++i) EXPECT_EQ(a[i], b[i]) << i;
}

TEST(DemSleep, RefusedWithAMovingWall) {
  System s(sleepy(0.005));
  s.add_material({"concrete", 2.12e10, 0.25});
  Wall w = Wall::plane("piston", {0, 0, 0}, {0, 0, 1});
  w.velocity = {0, 0, 0.1};
  s.add_wall(w);
  s.add_clump(s.add_template(Template::sphere("b", 2.5e-3, 2100)), {0, 0, 0.01});
  EXPECT_THROW(s.step(), Error);
}
