// The decomposition of a field-scale grid planned for 1 to 1024 ranks (docs/performance.md):
// for each rank count, Zoltan's RCB boxes weighted by work (the pile's cells carry the DEM's
// cost), and per box the cells, the fluid's ghost cells and the DEM's ghost region. Runs on one
// process: the boxes are a plan (PartitionOptions::parts), not a run.
//
//   uwblast_halo_plan NX NY NZ PILE_LO_X PILE_HI_X PILE_LO_Y PILE_HI_Y PILE_LO_Z PILE_HI_Z
//                     PILE_WEIGHT FLUID_GHOST DEM_GHOST
#include <fmt/format.h>

#include <algorithm>
#include <cstdlib>

#include "uwblast/parallel/decomposition.hpp"

using namespace uwb::par;

int main(int argc, char** argv) {
  if (argc != 13) {
    fmt::print(stderr, "usage: {} NX NY NZ PILE_BOX(6) PILE_WEIGHT FLUID_GHOST DEM_GHOST\n",
               argv[0]);
    return 2;
  }
  int a[12];
  for (int i = 0; i < 12; ++i) a[i] = std::atoi(argv[i + 1]);
  const IndexBox g = IndexBox::of_size(a[0], a[1], a[2]);
  const IndexBox pile{{a[3], a[5], a[7]}, {a[4], a[6], a[8]}};
  const double w_pile = a[9];
  const int fluid_ghost = a[10], dem_ghost = a[11];
  const Comm c = Comm::world();
  std::vector<double> work(g.cells(), 1.0);
  for (int k = pile.lo[2]; k < pile.hi[2]; ++k)
    for (int j = pile.lo[1]; j < pile.hi[1]; ++j)
      for (int i = pile.lo[0]; i < pile.hi[0]; ++i) work[g.offset(i, j, k)] = w_pile;
  auto work_in = [&](const IndexBox& b) {
    return double(b.cells()) + (w_pile - 1) * double(b.intersect(pile).cells());
  };
  double total = work_in(g);
  fmt::print(
      "| ranks | work imbalance | max cells | max fluid ghosts / cells | "
      "max pile cells | max DEM ghost pile cells / pile cells |\n|---|---|---|---|---|---|\n");
  for (int parts : {1, 2, 4, 8, 16, 64, 256, 1024}) {
    PartitionOptions o;
    o.parts = parts;
    const Decomposition d = partition(c, Decomposition::on_root(g, 1), work, o);
    double wmax = 0, ghost_ratio = 0, dem_ratio = 0;
    std::size_t cmax = 0, pmax = 0;
    for (auto& b : d.boxes()) {
      wmax = std::max(wmax, work_in(b));
      cmax = std::max(cmax, b.cells());
      const double gh = double(b.grown(fluid_ghost, g).cells() - b.cells());
      ghost_ratio = std::max(ghost_ratio, gh / double(b.cells()));
      const std::size_t own_pile = b.intersect(pile).cells();
      pmax = std::max(pmax, own_pile);
      if (own_pile > 0) {
        const double ghost_pile = double(b.grown(dem_ghost, g).intersect(pile).cells() - own_pile);
        dem_ratio = std::max(dem_ratio, ghost_pile / double(own_pile));
      }
    }
    fmt::print("| {} | {:.3f} | {} | {:.3f} | {} | {:.2f} |\n", parts, wmax / (total / parts), cmax,
               ghost_ratio, pmax, dem_ratio);
  }
  return 0;
}
