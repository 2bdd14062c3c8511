// Delayed gas regions (a multi-hole shot's later holes): a region that fires at t_d makes the
// bubble a region at t = 0 makes, shifted by t_d; the steps land on t_d; the order of the
// regions and the pressure of one already filled are checked.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "uwblast/core/error.hpp"
#include "uwblast/fluid/solver.hpp"

namespace uwb::fluid {
namespace {

FluidParams tank(double start_time) {
  FluidParams p;
  p.water_level = 0.12;
  GasRegion g;
  g.center = {0.05, 0.05, 0.06};
  g.radius = 0.02;
  g.pressure = 3e5;
  g.start_time = start_time;
  p.gas_regions.push_back(g);
  return p;
}

Grid tank_grid() {
  return Grid::uniform({0, 0, 0}, {0.1, 0.1, 0.15}, {10, 10, 15});
}

struct Sample {
  double t, volume;
};

// The charge gas volume after each step until t_end.
std::vector<Sample> run(Solver& s, double t_end) {
  std::vector<Sample> v{{s.time(), s.charge_gas_volume()}};
  while (s.time() < t_end) {
    s.step(1.0);
    v.push_back({s.time(), s.charge_gas_volume()});
  }
  return v;
}

double volume_at(const std::vector<Sample>& v, double t) {
  auto it =
      std::lower_bound(v.begin(), v.end(), t, [](const Sample& a, double x) { return a.t < x; });
  if (it == v.begin()) return it->volume;
  if (it == v.end()) return v.back().volume;
  const auto& a = *(it - 1);
  return a.volume + (it->volume - a.volume) * (t - a.t) / (it->t - a.t);
}

TEST(DelayedCharge, FiresTheBubbleOfARegionAtZeroShiftedByItsDelay) {
  constexpr double t_d = 2e-3, span = 4e-3;
  Solver now(tank_grid(), tank(0.0)), later(tank_grid(), tank(t_d));
  EXPECT_EQ(now.regions_fired(), 1u);
  EXPECT_EQ(later.regions_fired(), 0u);
  EXPECT_EQ(later.charge_gas_volume(), 0.0);  // no charge gas before its time
  const auto a = run(now, span);
  const auto b = run(later, t_d + span);
  EXPECT_EQ(later.regions_fired(), 1u);
  // A step ends on t_d (the region fires at the start of the next).
  const bool landed = std::any_of(b.begin(), b.end(),
                                  [&](const Sample& s) { return std::abs(s.t - t_d) <= 1e-15; });
  EXPECT_TRUE(landed);
  for (const auto& s : b) {
    if (s.t <= t_d) {
      ASSERT_EQ(s.volume, 0.0) << "charge gas before t_d, at t = " << s.t;
    }
  }
  // The bubble grows and pulsates alike: the water before t_d was at rest, and the region's gas
  // fills the same share of the same cells at the same pressure (measured: 2e-6 of the peak).
  const double v_max = std::max_element(a.begin(), a.end(), [](auto& x, auto& y) {
                         return x.volume < y.volume;
                       })->volume;
  ASSERT_GT(v_max, 1.5 * a.front().volume);  // it expands: a real bubble, not a fixed one
  // From the first step on (at t_d itself the gas is not there yet: it fills as the next starts).
  double worst = 0;
  for (const auto& s : a)
    if (s.t > 0) worst = std::max(worst, std::abs(volume_at(b, t_d + s.t) - s.volume));
  EXPECT_LT(worst, 1e-4 * v_max) << "largest volume difference " << worst << " of " << v_max;
  // The first step after each fill: the same charge gas mass (the same adiabat).
  Solver one(tank_grid(), tank(0.0)), two(tank_grid(), tank(t_d));
  one.step(1.0);
  while (two.regions_fired() == 0) two.step(1.0);
  EXPECT_NEAR(two.charge_gas_mass(), one.charge_gas_mass(), 1e-3 * one.charge_gas_mass());
}

TEST(DelayedCharge, RegionsOutOfFiringOrderAreRefused) {
  FluidParams p = tank(3e-3);
  p.gas_regions.push_back(p.gas_regions.front());
  p.gas_regions.back().start_time = 1e-3;
  EXPECT_THROW(Solver(tank_grid(), p), Error);
}

TEST(DelayedCharge, APressureIsSetBeforeTheRegionFiresOnly) {
  Solver s(tank_grid(), tank(1e-4));
  s.set_region_pressure(0, 4e5);  // before: taken
  EXPECT_GT(s.region_fill(0).pore_volume, 0.0);
  while (s.regions_fired() == 0) s.step(1.0);
  EXPECT_GT(s.charge_mean_pressure(), 2e5);
  EXPECT_THROW(s.set_region_pressure(0, 4e5), Error);
}

}  // namespace
}  // namespace uwb::fluid
