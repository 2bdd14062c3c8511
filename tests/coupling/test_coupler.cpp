#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "uwblast/core/error.hpp"
#include "uwblast/coupling/coupler.hpp"
#include "uwblast/coupling/prescribed.hpp"

using namespace uwb;
using namespace uwb::coupling;

namespace {
const Vec3 g{0, 0, -9.81};

BlockSet random_blocks(int n, unsigned seed) {
  BlockSet b;
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(0.02, 0.18), s(-1, 1);
  for (int i = 0; i < n; ++i)
    b.add_sphere({u(rng), u(rng) * 0.5, u(rng) * 0.5}, 0.0124, 2100, {s(rng), s(rng), s(rng)},
                 {20 * s(rng), 20 * s(rng), 20 * s(rng)});
  return b;
}

double rel_imbalance(const ExchangeTotals& t) {
  return norm(t.exchanged + t.on_fluid) / t.magnitude;
}
}  // namespace

// Every force on (and reaction from) blocks moving through a swirling, unsteady flow with a
// pressure gradient: the sum over blocks equals minus the sum over cells of (S - K u) V.
TEST(Coupler, MomentumBalanceInAMovingCase) {
  const auto grid = uwb::Grid(uwb::graded_nodes(0, 0.2, 0.02, 0.08, 0.12, 0.01),
                              uwb::graded_nodes(0, 0.1, 0.02, 0.04, 0.06, 0.01),
                              uwb::graded_nodes(0, 0.1, 0.02, 0.0, 0.03, 0.01));
  for (bool pressure_reaction : {false, true}) {
    CouplingOptions o = options_for("full");
    o.forces.added_mass = true;
    o.pressure_reaction = pressure_reaction;
    Coupler c(grid, {}, o);
    PrescribedFlow f(grid);
    auto b = random_blocks(200, 3);
    for (int step = 0; step < 3; ++step) {
      const double t = 1e-3 * step;
      f.set_velocity([&](const Vec3& x) {
        return Vec3{std::sin(30 * x.y + t), std::cos(20 * x.z) * (1 + t), 0.3 * std::sin(40 * x.x)};
      });
      f.set_pressure([&](const Vec3& x) { return 1e5 - 998 * 9.81 * x.z + 2e3 * x.x * x.y; });
      c.update_fraction(b.view(), step ? 1e-3 : 0.0);
      c.exchange(b.view(), f.view(), 1e-3);
      EXPECT_LT(rel_imbalance(c.totals()), 1e-12);
      // The fluid step changes u: the drag on the blocks follows with the same beta.
      f.set_velocity([&](const Vec3& x) { return Vec3{0.5 * x.z, std::sin(10 * x.x), -0.2}; });
      c.finish(f.view());
      EXPECT_LT(rel_imbalance(c.totals()), 1e-12);
      EXPECT_GT(norm(c.totals().on_blocks), 0);
      for (std::size_t p = 0; p < b.x.size(); ++p) b.x[p] += 1e-3 * b.v[p], b.v[p] *= 0.9;
    }
    EXPECT_GT(norm(c.totals().added_mass), 0);  // exercised from the second exchange on
    EXPECT_GT(norm(c.totals().lift), 0);
  }
}

TEST(Coupler, PressureGradientForceInAUniformGradient) {
  const auto grid = uwb::Grid(uwb::graded_nodes(0, 0.2, 0.02, 0.08, 0.12, 0.01),
                              uwb::graded_nodes(0, 0.1, 0.02, 0.04, 0.06, 0.01),
                              uwb::graded_nodes(0, 0.1, 0.02, 0.0, 0.03, 0.01));
  const Vec3 gp{4.1e4, -1.3e4, 2.2e4};
  PrescribedFlow f(grid);
  f.set_pressure([&](const Vec3& x) { return 2e5 + dot(gp, x); });
  auto b = random_blocks(50, 5);
  Coupler c(grid, {}, options_for("full"));
  c.update_fraction(b.view(), 0);
  c.exchange(b.view(), f.view(), 1e-3);
  for (std::size_t p = 0; p < b.x.size(); ++p) {
    const Vec3 expect = -b.volume[p] * gp;
    EXPECT_LT(norm(c.forces().pressure[p] - expect), 1e-12 * norm(expect));
  }
}

// Still, hydrostatic water: -V grad p is the study's buoyancy rho V g (Eq. 4), and with no slip
// the net fluid force on a resting block is exactly that.
TEST(Coupler, StillWaterNetForceIsBuoyancy) {
  const auto grid = uwb::Grid::uniform({0, 0, 0}, {0.1, 0.1, 0.2}, {5, 5, 10});
  PrescribedFlow f(grid);
  f.set_pressure([&](const Vec3& x) { return 1.01325e5 + 998 * 9.81 * (0.2 - x.z); });
  BlockSet b;
  b.add_sphere({0.043, 0.051, 0.087}, 0.0124, 2100);
  for (const char* name : {"full", "paper"}) {
    Coupler c(grid, {}, options_for(name));
    c.update_fraction(b.view(), 0);
    c.exchange(b.view(), f.view(), 1e-3);
    const Vec3 buoy = -998 * b.volume[0] * g;
    EXPECT_LT(norm(c.force(0) - buoy), 1e-12 * norm(buoy)) << name;
  }
}

namespace {
// Terminal velocity of a sphere from the force balance with Dallavalle's drag, by bisection.
double dallavalle_terminal(double d, double rho_p, double rho, double mu) {
  const double weight = (rho_p - rho) * M_PI / 6 * d * d * d * 9.81;
  double lo = 0, hi = 10;
  for (int i = 0; i < 200; ++i) {
    const double v = 0.5 * (lo + hi), re = rho * d * v / mu;
    const double drag = M_PI * d * d / 8 * dallavalle_cd(re) * rho * v * v;
    (drag > weight ? hi : lo) = v;
  }
  return 0.5 * (lo + hi);
}
}  // namespace

TEST(Coupler, SettlingSphereReachesDallavalleTerminalVelocity) {
  const auto grid = uwb::Grid::uniform({0, 0, 0}, {0.2, 0.2, 2.0}, {10, 10, 100});
  PrescribedFlow f(grid);
  f.set_pressure([&](const Vec3& x) { return 1e5 + 998 * 9.81 * (2.0 - x.z); });
  BlockSet b;
  const double d = 0.0124;
  b.add_sphere({0.1, 0.1, 1.9}, d, 2100);
  CouplingOptions o = options_for("paper");
  o.two_way = false;
  Coupler c(grid, {}, o);
  const double dt = 1e-4;
  // 1 s: the speed approaches its terminal value by a factor 5 every 0.1 s (2e-7 of it at 1 s,
  // 500 times inside the tolerance; 6e-14 at 2 s).
  for (int n = 0; n < 10000 && b.x[0].z > 0.1; ++n) {
    c.update_fraction(b.view(), dt);
    c.exchange(b.view(), f.view(), dt);
    b.v[0] += dt * (c.force(0) / b.m[0] + g);
    b.x[0] += dt * b.v[0];
  }
  const double vt = dallavalle_terminal(d, 2100, 998, 1e-3);
  EXPECT_NEAR(-b.v[0].z, vt, 1e-4 * vt);
  EXPECT_GT(vt, 0.3);  // about 0.43 m/s for a 2.1 g block
}

TEST(Coupler, FractionRateIsTheChangeOverTheInterval) {
  const auto grid = uwb::Grid::uniform({0, 0, 0}, {0.1, 0.1, 0.1}, {10, 10, 10});
  BlockSet b;
  b.add_sphere({0.05, 0.05, 0.05}, 0.0124, 2100);
  Coupler c(grid, {}, options_for("full"));
  c.update_fraction(b.view(), 0);
  for (double r : c.deps_dt()) EXPECT_EQ(r, 0.0);
  const std::vector<double> e0(c.eps().begin(), c.eps().end());
  b.x[0].x += 1e-3;
  c.update_fraction(b.view(), 2e-3);
  double max_rate = 0;
  for (std::size_t i = 0; i < e0.size(); ++i) {
    EXPECT_NEAR(c.deps_dt()[i], (c.eps()[i] - e0[i]) / 2e-3, 1e-9);
    max_rate = std::max(max_rate, std::abs(c.deps_dt()[i]));
  }
  EXPECT_GT(max_rate, 0);
}

TEST(Coupler, OneWayLeavesTheFluidAloneAndBadInputIsAnError) {
  const auto grid = uwb::Grid::uniform({0, 0, 0}, {0.1, 0.1, 0.1}, {5, 5, 5});
  PrescribedFlow f(grid);
  f.set_velocity([](const Vec3&) { return Vec3{0.3, 0, 0}; });
  auto b = random_blocks(5, 1);
  for (auto& x : b.x) x = x * 0.5;
  for (auto& v : b.v) v = {};
  CouplingOptions o = options_for("full");
  o.two_way = false;
  Coupler c(grid, {}, o);
  EXPECT_THROW(c.exchange(b.view(), f.view(), 1e-3), Error);  // no fraction yet
  c.update_fraction(b.view(), 0);
  c.exchange(b.view(), f.view(), 1e-3);
  for (double k : c.drag_k()) EXPECT_EQ(k, 0.0);
  EXPECT_GT(c.forces().drag[0].x, 0);
  b.x[0].x = NAN;
  EXPECT_THROW(c.update_fraction(b.view(), 1e-3), Error);
  o.kernel.eps_min = 0;
  EXPECT_THROW(Coupler(grid, {}, o), Error);
}

// The viscous torque's reaction: a couple on each spinning block's stencil, no net force, the
// moment minus the torques on the blocks (graded grid; blocks next to the walls, where the
// stencils are cut). The linear momentum balance is untouched.
TEST(Coupler, TorqueReactionIsACoupleOfMinusTheTorque) {
  const auto grid = uwb::Grid(uwb::graded_nodes(0, 0.2, 0.02, 0.08, 0.12, 0.01),
                              uwb::graded_nodes(0, 0.1, 0.02, 0.04, 0.06, 0.01),
                              uwb::graded_nodes(0, 0.1, 0.02, 0.0, 0.03, 0.01));
  CouplingOptions o = options_for("full");
  o.forces.drag = "none", o.forces.pressure = "none", o.forces.lift = "none";
  PrescribedFlow f(grid);
  f.set_velocity([](const Vec3& x) { return Vec3{std::sin(30 * x.y), 0.2 * x.z, 0}; });
  auto b = random_blocks(200, 9);
  Coupler c(grid, {}, o);
  c.update_fraction(b.view(), 0);
  c.exchange(b.view(), f.view(), 1e-3);
  Vec3 force, moment, torque;
  double scale = 0;
  for (int k = 0; k < grid.nz(); ++k)
    for (int j = 0; j < grid.ny(); ++j)
      for (int i = 0; i < grid.nx(); ++i) {
        const std::size_t n = grid.index(i, j, k);
        const Vec3 fc = grid.volume(i, j, k) * Vec3{c.sx()[n], c.sy()[n], c.sz()[n]};
        force += fc, moment += cross(grid.center(i, j, k), fc), scale += norm(fc);
      }
  for (std::size_t p = 0; p < b.size(); ++p) torque += c.torque(p);
  double sum_t = 0;
  for (std::size_t p = 0; p < b.size(); ++p) sum_t += norm(c.torque(p));
  EXPECT_GT(sum_t, 0);
  EXPECT_LT(norm(force), 1e-13 * scale);
  EXPECT_LT(norm(moment + torque), 1e-12 * sum_t);
  EXPECT_LT(norm(c.totals().torque - torque), 1e-14 * sum_t);
  EXPECT_EQ(c.totals().unheld_torque, 0.0);
  EXPECT_LT(norm(c.totals().on_fluid), 1e-13 * scale);
  // A stencil in a line (one cell across in y and z) cannot hold a couple: counted, not spread.
  const auto line = uwb::Grid::uniform({0, 0, 0}, {0.2, 0.01, 0.01}, {20, 1, 1});
  BlockSet one;
  one.add_sphere({0.1, 0.005, 0.005}, 0.0124, 2100, {}, {0, 50, 0});
  Coupler cl(line, {}, o);
  PrescribedFlow fl(line);
  cl.update_fraction(one.view(), 0);
  cl.exchange(one.view(), fl.view(), 1e-3);
  EXPECT_NEAR(cl.totals().unheld_torque, norm(cl.torque(0)), 1e-15);
  EXPECT_GT(cl.totals().unheld_torque, 0);
}
