// The coupled driver over the ranks of this run (CTest: 1 to 4 ranks) against the same run on
// the whole grid in each process: 48 flat-faced blocks thrown up through a small tank of water,
// the DEM split with the fluid's boxes. Half way the boxes are cut again for other work (as when
// the pile has moved: CoupledDriver::repartition), and the fluid, the coupler's part and the
// DEM's regions move with them. Every block must end where the whole grid's run puts it, to the
// round-off of the ranks' sums (the pressure solve at 1e-12).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <memory>

#include "uwblast/cfddem/driver.hpp"

namespace uwb::cfddem {
namespace {

namespace fs = std::filesystem;
const Vec3 kTank{0.12, 0.08, 0.16};

std::unique_ptr<fluid::Solver> make_fluid(const par::Comm& comm) {
  fluid::FluidParams p;
  p.water_level = 0.12;
  p.eps_min = 0.01;
  p.pressure_strain_tol = 1e-12;
  const int ghost = 6;  // the coupling kernel's reach on 1 cm cells
  return std::make_unique<fluid::Solver>(Grid::uniform({0, 0, 0}, kTank, {12, 8, 16}), p, comm,
                                         ghost);
}

dem::System make_dem() {
  dem::Params p;
  p.dt = 1e-5;
  p.bounds_lo = {-0.01, -0.01, -0.01};
  p.bounds_hi = kTank + Vec3{0.01, 0.01, 0.5};
  dem::System s(p);
  dem::Material m;
  m.name = "mortar";
  m.youngs_modulus = 1e8;
  s.add_material(m);
  s.add_template(dem::Template::rounded_box("block", 0.01, 0.001, 2100));
  s.add_wall(dem::Wall::box("tank", {0, 0, 0}, kTank + Vec3{0, 0, 1.0}, true));
  for (int k = 0; k < 2; ++k)
    for (int j = 0; j < 4; ++j)
      for (int i = 0; i < 6; ++i)
        s.add_clump(0, {0.02 + 0.016 * i, 0.016 + 0.016 * j, 0.03 + 0.02 * k}, {},
                    {0.3 * (i - 2.5), 0.2 * (j - 1.5), 1.0 + 0.5 * k}, {});
  return s;
}

CoupledOptions options() {
  CoupledOptions o;
  o.coupling = coupling::options_for("full");
  o.dem_steps_per_fluid_step = 10;
  o.rebalance_above = 0;  // the test moves the boxes itself
  return o;
}

// Boxes cut for work piled at the top: other boxes than the fluid's first.
par::Decomposition skewed(const par::Comm& world, const par::Decomposition& now) {
  const par::IndexBox& own = now.box(world.rank());
  std::vector<double> work;
  for (int k = own.lo[2]; k < own.hi[2]; ++k)
    for (int j = own.lo[1]; j < own.hi[1]; ++j)
      for (int i = own.lo[0]; i < own.hi[0]; ++i) work.push_back(k >= 10 ? 30.0 : 1.0);
  return par::partition(world, now, work);
}

// The largest distance between a block's positions in the two runs, over the blocks' travel.
double run_and_compare(bool repartition) {
  const par::Comm world = par::Comm::world();
  auto fluid_dist = make_fluid(world), fluid_whole = make_fluid(par::Comm::self());
  dem::System dem_dist = make_dem(), dem_whole = make_dem();
  CoupledDriver dist(dem_dist, *fluid_dist, options()), whole(dem_whole, *fluid_whole, options());
  dist.prime_fraction(), whole.prime_fraction();
  EXPECT_EQ(world.size() > 1, dem_dist.distributed());
  for (int s = 0; s < 80; ++s) {
    if (repartition && s == 40) {
      const par::Decomposition next = skewed(world, fluid_dist->decomposition());
      EXPECT_EQ(world.size() > 1, next.boxes() != fluid_dist->decomposition().boxes());
      dist.repartition(next);
      EXPECT_TRUE(fluid_dist->decomposition().boxes() == next.boxes());
    }
    dist.step(), whole.step();
  }
  double worst = 0, travel = 0;
  const std::vector<Vec3> x0 = make_dem().position();
  for (std::size_t b = 0; b < dem_whole.num_clumps(); ++b) {
    worst = std::max(worst, norm(dem_dist.position()[b] - dem_whole.position()[b]));
    travel = std::max(travel, norm(dem_whole.position()[b] - x0[b]));
  }
  EXPECT_GT(travel, 5e-3);  // the blocks have moved (m)
  if (repartition && world.size() > 1) {
    EXPECT_EQ(dist.rebalances(), 1);
  }
  std::printf("largest difference %.3g of the largest travel %.3g m\n", worst / travel, travel);
  return worst / travel;
}

TEST(CoupledDriverRanks, BlocksFollowTheWholeGridRun) {
  EXPECT_LE(run_and_compare(false), 1e-9);
}

TEST(CoupledDriverRanks, ARepartitionHalfWayChangesNothing) {
  EXPECT_LE(run_and_compare(true), 1e-9);
}

// A checkpoint written after a re-partition holds the new boxes: a run resumed from it (built
// on the first boxes, as a resumed run is) takes them back and continues bit for bit.
TEST(CoupledDriverRanks, ACheckpointAfterARepartitionResumesOnItsBoxes) {
  const par::Comm world = par::Comm::world();
  auto fluid_through = make_fluid(world);
  dem::System dem_through = make_dem();
  CoupledDriver through(dem_through, *fluid_through, options());
  through.prime_fraction();
  // One folder per rank count: CTest runs the np1..np4 tests side by side.
  const fs::path dir =
      fs::temp_directory_path() / ("uwb_driver_ranks_ckpt_np" + std::to_string(world.size()));
  if (world.root()) fs::remove_all(dir), fs::create_directories(dir);
  world.barrier();
  const fs::path file = dir / ("rank" + std::to_string(world.rank()) + ".h5");
  for (int s = 0; s < 30; ++s) {
    if (s == 10) through.repartition(skewed(world, fluid_through->decomposition()));
    if (s == 20) {
      checkpoint::Writer w(file);
      dem_through.save(w, "dem/");
      fluid_through->save(w, "fluid");
      through.save(w, "coupled");
      w.commit();
    }
    through.step();
  }
  auto fluid_resumed = make_fluid(world);
  dem::System dem_resumed = make_dem();
  CoupledDriver resumed(dem_resumed, *fluid_resumed, options());
  const checkpoint::Reader r(file);
  dem_resumed.load(r, "dem/");
  fluid_resumed->load(r, "fluid");
  resumed.load(r, "coupled");
  EXPECT_TRUE(fluid_resumed->decomposition().boxes() == fluid_through->decomposition().boxes());
  for (int s = 20; s < 30; ++s) resumed.step();
  long long differ = 0;
  for (std::size_t b = 0; b < dem_through.num_clumps(); ++b)
    differ += dem_resumed.owns(int(b)) &&
              (norm(dem_resumed.position()[b] - dem_through.position()[b]) != 0.0 ||
               norm(dem_resumed.velocity()[b] - dem_through.velocity()[b]) != 0.0);
  EXPECT_EQ(world.sum(differ), 0);
  const auto& p = fluid_through->pressure();
  EXPECT_TRUE(std::equal(p.begin(), p.end(), fluid_resumed->pressure().begin()));
}

}  // namespace
}  // namespace uwb::cfddem
