#pragma once
// The pressure Helmholtz problem on the structured grid, solved by hypre's Struct interface
// (PFMG-preconditioned PCG) through MPI. Each rank of the communicator gives its own box of the
// grid (no rank holds the whole grid); on one rank the box is the grid. Grid, stencil, matrix
// and vectors are created once; each solve only refills the coefficients.
#include <vector>

#include "uwblast/parallel/comm.hpp"
#include "uwblast/parallel/index_box.hpp"

namespace uwb::fluid {

/// Settings of the PFMG-preconditioned PCG solve.
struct PressureSolverOptions {
  int max_iter = 200;
  int relax_type = 2;       // PFMG relaxation: 1 weighted Jacobi, 2 symmetric red/black GS
  int skip_relax = 1;       // 1: skip relaxation on the levels where it does not pay
  int rap_type = 0;         // coarse operators: 0 Galerkin, 1 non-Galerkin (PARFLOW)
  int setup_interval = 20;  // solves between rebuilds of the PFMG hierarchy
};

class PressureSolver {
 public:
  /// Stored stencil entries per cell of the symmetric 7-point matrix, in this order: centre,
  /// -x, -y, -z (the +d entry of a cell is the -d entry of its upper neighbour). Half the
  /// matrix to stream through memory in every matrix-vector product and relaxation sweep.
  static constexpr int kStencil = 4;
  /// `own`: this rank's box of cells (global indices); the boxes of the ranks tile the grid.
  /// The hierarchy is rebuilt every `setup_interval` solves (and when the iteration count has
  /// grown by half since the last rebuild). Collective over `comm`.
  PressureSolver(const par::Comm& comm, const par::IndexBox& own, PressureSolverOptions options);
  ~PressureSolver();
  PressureSolver(const PressureSolver&) = delete;
  PressureSolver& operator=(const PressureSolver&) = delete;

  /// Solve A x = b until ||b - A x||_2 <= abs_tol (the norm over all ranks); `coeffs` holds
  /// kStencil values per cell of the own box (cell-major, x fastest; the -d entry of a cell on
  /// the grid's lower boundary is 0), x is the initial guess on entry. Collective. Returns false
  /// when hypre did not converge. `residual` is the final ||b - A x||_2.
  /// `keep_preconditioner`: a re-solve of a matrix changed in a few rows (the vapour floor's
  /// passes): the current hierarchy serves it, and the rebuild rule neither counts it nor
  /// learns from its few iterations.
  bool solve(const std::vector<double>& coeffs, const std::vector<double>& rhs,
             std::vector<double>& x, double abs_tol, int& iterations, double& residual,
             bool keep_preconditioner = false);

  /// What decides the coming solves besides their inputs (for checkpoints): the counters of
  /// the rebuild rule and the coefficients the current hierarchy was built from (empty: none
  /// built yet). hypre's objects are not saved: restore() has the next solve rebuild the
  /// hierarchy from these coefficients first, so that it continues bit for bit.
  struct SetupState {
    long long since_setup = 0, last_iter = 0, iter_after_setup = 0;
    std::vector<double> coeffs;
  };
  SetupState setup_state() const;
  void restore(SetupState state);

 private:
  struct Impl;
  Impl* impl_;
};

}  // namespace uwb::fluid
