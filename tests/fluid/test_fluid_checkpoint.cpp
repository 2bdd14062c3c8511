// Exact restart of the fluid solver: a tank with a burning charge-gas bubble and particle
// inputs (fluid fraction falling, drag, source) run N steps straight through, and run k steps,
// saved, loaded into a fresh solver built the same way and run on to N; every field, the time
// and the step controller must match bit for bit. A checkpoint of another grid is refused.
#include <gtest/gtest.h>

#include <cstring>
#include <filesystem>
#include <memory>

#include "uwblast/core/error.hpp"
#include "uwblast/fluid/solver.hpp"

namespace uwb::fluid {
namespace {

namespace fs = std::filesystem;
constexpr int kSteps = 40;

Grid tank_grid(int n) {
  return Grid::uniform({0, 0, 0}, {0.1, 0.1, 0.15}, {n, n, n * 3 / 2});
}

// delayed: a second, smaller region fires at 1.2e-4 s (about the 12th step).
std::unique_ptr<Solver> make_tank(int n = 8, bool delayed = false) {
  FluidParams p;
  p.water_level = 0.12;
  GasRegion g;
  g.center = {0.05, 0.05, 0.06};
  g.radius = 0.02;
  g.pressure = 3e5;
  p.gas_regions.push_back(g);
  if (delayed) {
    g.center = {0.05, 0.05, 0.1}, g.radius = 0.012, g.pressure = 5e5, g.start_time = 1.2e-4;
    p.gas_regions.push_back(g);
  }
  p.charge_burn = constant_heat(50.0, 2e-4);  // burning over the first steps
  auto s = std::make_unique<Solver>(tank_grid(n), p);
  // Particle inputs, as a coupler would leave them: the fraction falling in a corner, drag and
  // a source in a band of cells.
  for (std::size_t c = 0; c < s->grid().cells(); ++c) {
    if (c % 7 == 0) s->eps()[c] = 0.8, s->deps_dt()[c] = -200.0;
    if (c % 5 == 0) s->particle_drag()[c] = 3e4, s->particle_source()[c] = {50.0, -20.0, 100.0};
  }
  return s;
}

template <class T>
bool same_bits(const std::vector<T>& a, const std::vector<T>& b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(T)) == 0;
}
bool same_bits(double a, double b) {
  return std::memcmp(&a, &b, sizeof a) == 0;
}

void expect_same_state(const Solver& a, const Solver& b) {
  EXPECT_TRUE(same_bits(a.time(), b.time())) << a.time() << " vs " << b.time();
  EXPECT_EQ(a.steps(), b.steps());
  EXPECT_TRUE(same_bits(a.last_step().dt, b.last_step().dt));
  EXPECT_EQ(a.last_step().pressure_iterations, b.last_step().pressure_iterations);
  EXPECT_TRUE(same_bits(a.last_step().pressure_residual, b.last_step().pressure_residual));
  EXPECT_TRUE(same_bits(a.charge_heat_released(), b.charge_heat_released()));
  EXPECT_TRUE(same_bits(a.charge_gas_mass(), b.charge_gas_mass()));
  EXPECT_TRUE(same_bits(a.pressure(), b.pressure())) << "pressure";
  EXPECT_TRUE(same_bits(a.alpha(), b.alpha())) << "alpha";
  EXPECT_TRUE(same_bits(a.charge_fraction(), b.charge_fraction())) << "tag";
  EXPECT_TRUE(same_bits(a.density(), b.density())) << "density";
  EXPECT_TRUE(same_bits(a.viscosity(), b.viscosity())) << "viscosity";
  EXPECT_TRUE(same_bits(a.eps(), b.eps())) << "eps";
  for (int d = 0; d < 3; ++d)
    EXPECT_TRUE(same_bits(a.face_velocity(d), b.face_velocity(d))) << "face velocity " << d;
}

fs::path scratch(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / ("uwb_fluid_ckpt_" + name);
  fs::remove_all(d);
  fs::create_directories(d);
  return d / "checkpoint.h5";
}

void expect_restarts_exactly(bool delayed) {
  auto through = make_tank(8, delayed);
  for (int s = 0; s < kSteps; ++s) through->step(1.0);
  ASSERT_GT(through->charge_heat_released(), 0.0);
  ASSERT_EQ(through->regions_fired(), delayed ? 2u : 1u);
  // The burn and the pressure hierarchy's rebuilds (every 20 solves) fall between the stops.
  for (int k : {0, 1, 7, 20, 33}) {
    SCOPED_TRACE("stopped after step " + std::to_string(k));
    // Its own folder: the two restart tests run side by side under ctest -j.
    const fs::path file =
        scratch(std::string(delayed ? "delayed_" : "plain_") + "restart_" + std::to_string(k));
    {
      auto first = make_tank(8, delayed);
      for (int s = 0; s < k; ++s) first->step(1.0);
      checkpoint::Writer w(file);
      first->save(w, "fluid");
      w.commit();
    }
    auto resumed = make_tank(8, delayed);
    resumed->load(checkpoint::Reader(file), "fluid");
    EXPECT_EQ(resumed->steps(), k);
    for (int s = k; s < kSteps; ++s) resumed->step(1.0);
    expect_same_state(*through, *resumed);
  }
}

TEST(FluidCheckpoint, RestartAtAnyStepContinuesBitForBit) {
  expect_restarts_exactly(false);
}

// A delayed region fires between the stops (after step 7, before 20): a resumed run fires it
// once, at the same step, whether the checkpoint was written before or after.
TEST(FluidCheckpoint, RestartAcrossADelayedRegionContinuesBitForBit) {
  expect_restarts_exactly(true);
}

TEST(FluidCheckpoint, RefusesAnotherGrid) {
  const fs::path file = scratch("grid");
  {
    auto s = make_tank(8);
    s->step(1.0);
    checkpoint::Writer w(file);
    s->save(w, "fluid");
    w.commit();
  }
  auto other = make_tank(6);
  try {
    other->load(checkpoint::Reader(file), "fluid");
    FAIL() << "a checkpoint of another grid was loaded";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("fluid/solid"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace uwb::fluid
