// The coupler on each rank's part of a distributed grid (CTest: 1 to 4 ranks) against the coupler
// on the whole grid in the same process: 90 blocks scattered across the ranks' boundaries in a
// prescribed flow, two exchanges (the second with the blocks moved: d eps/dt, the added mass,
// with the forces the blocks were held at, gathered from their owners as a driver would).
// On the owned cells the fluid fraction, its rate and the sources S, K, and on every block the
// forces and torque of its owner, must be the whole grid's to the last bit: the part handles
// every block that reaches an owned cell, with the same stencil, in the same order. Without the
// exchange of the solid volume's ghosts, 2 ranks differ in 1002 cells and 25 blocks.
#include <gtest/gtest.h>

#include <cmath>

#include "uwblast/coupling/coupler.hpp"
#include "uwblast/parallel/decomposition.hpp"
#include "uwblast/parallel/transfer.hpp"

using namespace uwb;

namespace {

constexpr int kGhost = 4;  // the kernel (3 block diameters of 12.4 mm) reaches 2 cells of 10 mm

struct Flow {  // a prescribed flow over a grid's cells
  std::vector<double> ux, uy, uz, p, rho, mu;
  explicit Flow(const Grid& g) {
    for (int k = 0; k < g.nz(); ++k)
      for (int j = 0; j < g.ny(); ++j)
        for (int i = 0; i < g.nx(); ++i) {
          const Vec3 x = g.center(i, j, k);
          ux.push_back(0.3 * std::sin(20 * x.x) * std::cos(15 * x.y));
          uy.push_back(0.2 * std::cos(10 * x.z) + 0.1 * x.x);
          uz.push_back(0.1 * std::sin(30 * x.x + 5 * x.y));
          p.push_back(1e5 + 9810 * (0.12 - x.z) + 50 * std::sin(40 * x.y));
          rho.push_back(998), mu.push_back(1e-3);
        }
  }
  coupling::FluidView view(const Grid& g) const { return {&g, ux, uy, uz, p, rho, mu, {}}; }
};

struct Blocks {
  std::vector<Vec3> x, v, w;
  std::vector<double> volume, diameter, mass;
  Blocks() {
    std::uint64_t s = 12345;
    auto next = [&] {  // a portable LCG: every rank draws the same blocks
      s = s * 6364136223846793005ULL + 1442695040888963407ULL;
      return double(s >> 11) / double(1ULL << 53);
    };
    for (int b = 0; b < 90; ++b) {
      x.push_back({0.02 + 0.14 * next(), 0.02 + 0.10 * next(), 0.015 + 0.09 * next()});
      v.push_back({next() - 0.5, next() - 0.5, next() - 0.5});
      w.push_back({20 * (next() - 0.5), 20 * (next() - 0.5), 20 * (next() - 0.5)});
      volume.push_back(1e-6), diameter.push_back(0.0124), mass.push_back(2.1e-3);
    }
  }
  std::vector<Vec3> applied;  // the force the DEM held: every block's owner's, over all ranks
  coupling::ParticleView view() const { return {x, v, w, volume, diameter, mass, applied}; }
  void move(double dt) {
    for (std::size_t b = 0; b < x.size(); ++b) x[b] += dt * v[b];
  }
};

Grid part_of(const Grid& g, const par::IndexBox& s) {
  std::array<std::vector<double>, 3> n;
  for (int a = 0; a < 3; ++a)
    n[a].assign(g.nodes(a).begin() + s.lo[a], g.nodes(a).begin() + s.hi[a] + 1);
  return Grid(n[0], n[1], n[2]);
}

}  // namespace

TEST(CouplerRanks, OwnedCellsAndBlocksEqualTheWholeGrid) {
  const par::Comm world = par::Comm::world();
  const Grid global = Grid::uniform({0, 0, 0}, {0.18, 0.14, 0.12}, {18, 14, 12});
  const auto gbox = par::IndexBox::of_size(18, 14, 12);
  const par::Decomposition d =
      par::partition(world, par::Decomposition::on_root(gbox, world.size()), {});
  const par::Halo halo(world, d, kGhost);
  const par::IndexBox &own = halo.owned(), &st = halo.stored();
  const Grid local = part_of(global, st);
  coupling::CouplingOptions o;
  o.forces.added_mass = true;
  coupling::Coupler whole(global, {}, o), part(local, {}, o);
  coupling::GridPart gp;
  for (int a = 0; a < 3; ++a) {
    gp.own_lo[a] = own.lo[a] - st.lo[a], gp.own_hi[a] = own.hi[a] - st.lo[a];
    gp.at_lo[a] = st.lo[a] == 0, gp.at_hi[a] = st.hi[a] == gbox.hi[a];
  }
  gp.exchange = [&](std::vector<double>& a) { halo.exchange(a); };
  part.set_part(gp);
  const Flow fg(global), fl(local);
  Blocks blocks;
  long long mine = 0, differ_cells = 0, differ_blocks = 0;
  for (int round = 0; round < 2; ++round) {
    const double dt = round == 0 ? 0.0 : 2e-3;
    if (round == 1) blocks.move(dt);
    whole.update_fraction(blocks.view(), dt), part.update_fraction(blocks.view(), dt);
    whole.exchange(blocks.view(), fg.view(global), dt);
    part.exchange(blocks.view(), fl.view(local), dt);
    for (int k = own.lo[2]; k < own.hi[2]; ++k)
      for (int j = own.lo[1]; j < own.hi[1]; ++j)
        for (int i = own.lo[0]; i < own.hi[0]; ++i) {
          const std::size_t cw = global.index(i, j, k);
          const std::size_t cp = local.index(i - st.lo[0], j - st.lo[1], k - st.lo[2]);
          differ_cells +=
              part.eps()[cp] != whole.eps()[cw] || part.deps_dt()[cp] != whole.deps_dt()[cw] ||
              part.sx()[cp] != whole.sx()[cw] || part.sy()[cp] != whole.sy()[cw] ||
              part.sz()[cp] != whole.sz()[cw] || part.drag_k()[cp] != whole.drag_k()[cw];
        }
    // As the driver does: every block's force from its owner (a block that comes into a
    // rank's reach brings the force it was held at, which the added mass's history needs).
    std::vector<double> f(3 * blocks.x.size(), 0.0);
    for (std::size_t b = 0; b < blocks.x.size(); ++b)
      for (int a = 0; a < 3 && part.owns(b); ++a) f[3 * b + a] = part.force(b)[a];
    MPI_Allreduce(MPI_IN_PLACE, f.data(), int(f.size()), MPI_DOUBLE, MPI_SUM, world.raw());
    blocks.applied.resize(blocks.x.size());
    for (std::size_t b = 0; b < blocks.x.size(); ++b)
      blocks.applied[b] = {f[3 * b], f[3 * b + 1], f[3 * b + 2]};
    mine = 0;
    for (std::size_t b = 0; b < blocks.x.size(); ++b) {
      if (!part.owns(b)) continue;
      ++mine;
      const Vec3 fp = part.force(b), fw = whole.force(b), tp = part.torque(b), tw = whole.torque(b);
      differ_blocks += fp.x != fw.x || fp.y != fw.y || fp.z != fw.z || tp.x != tw.x ||
                       tp.y != tw.y || tp.z != tw.z;
    }
  }
  EXPECT_EQ(differ_cells, 0);
  EXPECT_EQ(differ_blocks, 0);
  EXPECT_EQ(world.sum(mine), 90);  // every block is one rank's
  EXPECT_GT(norm(whole.force(0)), 0.0);
}
