// hypre's Struct solve with the grid split over the ranks of this run (CTest: 1 to 4 ranks):
// each rank assembles and passes only its own box, and the solution matches the one-rank solve
// of the whole grid.
#include <gtest/gtest.h>

#include <cmath>

#include "uwblast/fluid/pressure.hpp"
#include "uwblast/parallel/decomposition.hpp"

using namespace uwb;

namespace {

// A variable-coefficient Helmholtz problem like the projection's: a storage term on the
// diagonal, face conductances between neighbours, closed outer faces.
double face(int d, int i, int j, int k) {
  return 1 + 0.5 * std::sin(0.7 * i + 1.3 * j + 2.1 * k + d);
}
double storage(int i, int j, int k) {
  return 0.05 + 0.04 * std::cos(0.3 * i - 0.8 * j + 0.4 * k);
}
double source(int i, int j, int k) {
  return std::sin(0.4 * i) * std::cos(0.5 * j) + 0.1 * k;
}

struct System {
  std::vector<double> coeffs, rhs;
};

System assemble(const par::IndexBox& g, const par::IndexBox& own) {
  constexpr int S = fluid::PressureSolver::kStencil;
  System s;
  s.coeffs.resize(own.cells() * S), s.rhs.resize(own.cells());
  for (int k = own.lo[2]; k < own.hi[2]; ++k)
    for (int j = own.lo[1]; j < own.hi[1]; ++j)
      for (int i = own.lo[0]; i < own.hi[0]; ++i) {
        const std::size_t c = own.offset(i, j, k);
        const int ijk[3] = {i, j, k};
        double diag = storage(i, j, k);
        for (int d = 0; d < 3; ++d) {
          int up[3] = {i, j, k};
          ++up[d];
          const bool low = ijk[d] > g.lo[d], high = up[d] < g.hi[d];
          const double a_lo = low ? face(d, i, j, k) : 0.0;
          const double a_hi = high ? face(d, up[0], up[1], up[2]) : 0.0;
          diag += a_lo + a_hi;
          s.coeffs[c * S + 1 + d] = -a_lo;
        }
        s.coeffs[c * S] = diag;
        s.rhs[c] = source(i, j, k);
      }
  return s;
}

std::vector<double> solve(const par::Comm& comm, const par::IndexBox& g, const par::IndexBox& own,
                          int& iterations) {
  System s = assemble(g, own);
  fluid::PressureSolver p(comm, own, {});
  std::vector<double> x(own.cells(), 0.0);
  double res = 0;
  EXPECT_TRUE(p.solve(s.coeffs, s.rhs, x, 1e-11, iterations, res));
  EXPECT_LE(res, 1e-10);
  return x;
}

}  // namespace

TEST(PressureRanks, SplitGridSolvesAsTheWholeGrid) {
  const par::Comm world = par::Comm::world();
  const par::IndexBox g = par::IndexBox::of_size(20, 16, 12);
  const par::Decomposition d =
      par::partition(world, par::Decomposition::on_root(g, world.size()), {});
  const par::IndexBox& own = d.box(world.rank());
  int it_split = 0, it_whole = 0;
  const std::vector<double> split = solve(world, g, own, it_split);
  const std::vector<double> whole = solve(par::Comm::self(), g, g, it_whole);
  double diff = 0, size = 0;
  for (int k = own.lo[2]; k < own.hi[2]; ++k)
    for (int j = own.lo[1]; j < own.hi[1]; ++j)
      for (int i = own.lo[0]; i < own.hi[0]; ++i) {
        const double a = split[own.offset(i, j, k)], b = whole[g.offset(i, j, k)];
        diff = std::max(diff, std::abs(a - b)), size = std::max(size, std::abs(b));
      }
  diff = world.max(diff), size = world.max(size);
  EXPECT_GT(size, 0.1);
  EXPECT_LT(diff / size, 1e-9) << "iterations split " << it_split << ", whole " << it_whole;
  // The same preconditioner on any split: the iteration count hardly moves.
  EXPECT_LE(std::abs(it_split - it_whole), 2);
}
