// The solver over MPI ranks: the grid's decomposition, each rank's part of it (its box grown by
// the ghost layers), the ghost exchanges of the cell and face arrays, and the pressure solve on the
// owned cells. On one rank the part is the whole grid and nothing is exchanged.
#include <fmt/format.h>

#include <algorithm>
#include <chrono>

#include "halos.hpp"
#include "uwblast/core/error.hpp"
#include "uwblast/core/log.hpp"

namespace uwb::fluid {

Solver::~Solver() = default;

par::Decomposition Solver::decompose(const par::Comm& comm, const Grid& global,
                                     const FluidParams& params, bool log_it) {
  const auto box = par::IndexBox::of_size(global.nx(), global.ny(), global.nz());
  if (comm.size() == 1) return par::Decomposition(box, {box});
  // Every fluid cell costs about the same; the cells of the DEM's blocks weigh their work more,
  // added to the cell's own (one criterion) or as a second criterion (by phase).
  const int nc = params.partition_by_phase ? 2 : 1, added = nc - 1;
  std::vector<double> work;
  if (comm.root() && (!params.partition_work.empty() || !params.partition_points.empty())) {
    work.assign(global.cells() * nc, 0.0);
    for (std::size_t c = 0; c < global.cells(); ++c) work[c * nc] = 1.0;
    for (int k = 0; k < global.nz(); ++k)
      for (int j = 0; j < global.ny(); ++j)
        for (int i = 0; i < global.nx(); ++i)
          for (const auto& w : params.partition_work)
            if (w.box.contains(global.center(i, j, k)))
              work[global.index(i, j, k) * nc + added] += w.weight;
    for (const Vec3& x : params.partition_points)
      work[global.index(global.locate(0, x.x), global.locate(1, x.y), global.locate(2, x.z)) * nc +
           added] += params.partition_point_weight;
  }
  par::PartitionOptions opt;
  opt.columns = params.partition_columns;
  opt.criteria = nc;
  par::Decomposition d =
      par::partition(comm, par::Decomposition::on_root(box, comm.size()), work, opt);
  if (log_it && comm.root() && !work.empty()) log_balance(d, work, nc);
  return d;
}

// Each criterion's largest share over the mean: what the slowest rank costs in each phase.
void Solver::log_balance(const par::Decomposition& d, const std::vector<double>& work, int nc) {
  const par::IndexBox& g = d.global();
  std::vector<double> cells(d.ranks(), 0), added(d.ranks(), 0);
  double total_cells = 0, total_added = 0;
  for (int r = 0; r < d.ranks(); ++r) {
    const par::IndexBox& b = d.box(r);
    cells[r] = double(b.cells());
    for (int k = b.lo[2]; k < b.hi[2]; ++k)
      for (int j = b.lo[1]; j < b.hi[1]; ++j)
        for (int i = b.lo[0]; i < b.hi[0]; ++i) {
          const std::size_t c = g.offset(i, j, k) * nc;
          added[r] += nc == 2 ? work[c + 1] : work[c] - 1.0;
        }
    total_cells += cells[r], total_added += added[r];
  }
  const double n = d.ranks();
  const double ci = *std::max_element(cells.begin(), cells.end()) / (total_cells / n);
  const double ai =
      total_added > 0 ? *std::max_element(added.begin(), added.end()) / (total_added / n) : 1;
  log::info(
      "fluid: {} boxes ({}); the largest has {:.3f} x the mean cells, {:.3f} x the mean "
      "block work",
      d.ranks(), nc == 2 ? "cells and blocks balanced each" : "balanced by their sum", ci, ai);
}

Grid Solver::local_grid(const Grid& global, const par::IndexBox& stored) {
  std::array<std::vector<double>, 3> nodes;
  for (int d = 0; d < 3; ++d) {
    const auto& n = global.nodes(d);
    nodes[d].assign(n.begin() + stored.lo[d], n.begin() + stored.hi[d] + 1);
  }
  return Grid(nodes[0], nodes[1], nodes[2]);
}

void Solver::make_halos() {
  const par::IndexBox& own = owned_box();
  if (own.empty())
    throw Error(fmt::format("fluid: rank {} of {} got no cells of the {} x {} x {} grid",
                            comm_.rank(), comm_.size(), global_.nx(), global_.ny(), global_.nz()));
  for (int d = 0; d < 3; ++d) {
    own_lo_[d] = own.lo[d] - stored_.lo[d], own_hi_[d] = own.hi[d] - stored_.lo[d];
    at_lo_[d] = stored_.lo[d] == 0, at_hi_[d] = stored_.hi[d] == global_.n(d);
    // The stencil stages run on the owned cells and kGhost layers around them; the ghosts
    // beyond (the coupling's reach) take their values from the exchanges after each stage.
    run_lo_[d] = std::max(0, own_lo_[d] - kGhost);
    run_hi_[d] = std::min(grid_.n(d), own_hi_[d] + kGhost);
  }
  if (comm_.size() > 1) halos_ = std::make_unique<Halos>(comm_, decomp_, ghost_);
}

Solver::RunBox Solver::run_faces(int d) const {
  RunBox b;
  for (int a = 0; a < 3; ++a) b.lo[a] = run_lo_[a], b.hi[a] = run_hi_[a] + (a == d ? 1 : 0);
  return b;
}

bool Solver::owns(std::size_t c) const {
  const int i = int(c % nx_), j = int(c / nx_ % ny_), k = int(c / (std::size_t(nx_) * ny_));
  return i >= own_lo_[0] && i < own_hi_[0] && j >= own_lo_[1] && j < own_hi_[1] &&
         k >= own_lo_[2] && k < own_hi_[2];
}

void Solver::exchange_cells(std::vector<double>& a) const {
  if (!halos_) return;
  const auto t0 = std::chrono::steady_clock::now();
  halos_->cells.exchange(a);
  halo_wall_ += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

void Solver::exchange_faces(std::array<std::vector<double>, 3>& a) const {
  if (!halos_) return;
  const auto t0 = std::chrono::steady_clock::now();
  for (int d = 0; d < 3; ++d) halos_->faces[d].exchange(a[d]);
  halo_wall_ += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

// hypre takes the owned cells' rows: on one rank the arrays as they are, else packed.
bool Solver::solve_pressure(double abs_tol, int& iterations, double& residual,
                            bool keep_preconditioner) {
  if (!halos_)
    return psolve_->solve(f_.coeffs, f_.work, f_.q, abs_tol, iterations, residual,
                          keep_preconditioner);
  constexpr int S = PressureSolver::kStencil;
  auto& h = *halos_;
  h.coeffs.clear(), h.rhs.clear(), h.x.clear();
  for_owned([&](int, int, int, std::size_t c) {
    h.coeffs.insert(h.coeffs.end(), &f_.coeffs[c * S], &f_.coeffs[c * S] + S);
    h.rhs.push_back(f_.work[c]), h.x.push_back(f_.q[c]);
  });
  const bool ok =
      psolve_->solve(h.coeffs, h.rhs, h.x, abs_tol, iterations, residual, keep_preconditioner);
  std::size_t n = 0;
  for_owned([&](int, int, int, std::size_t c) { f_.q[c] = h.x[n++]; });
  exchange_cells(f_.q);
  return ok;
}

}  // namespace uwb::fluid
