#pragma once
// The pressure Helmholtz problem on the structured grid, solved by hypre's Struct interface
// (PFMG-preconditioned PCG) through MPI (one rank owns the whole box for now; the same calls
// run distributed once the box is split). Grid, stencil, matrix and vectors are created once;
// each solve only refills the coefficients.
#include <vector>

namespace uwb::fluid {

/// Initialises MPI (once, finalised at exit) if the program has not done it.
void ensure_mpi();

class PressureSolver {
 public:
  /// Stencil entries per cell, in this order: centre, -x, +x, -y, +y, -z, +z.
  static constexpr int kStencil = 7;
  /// setup_interval: rebuild the PFMG hierarchy every this many solves (and when the
  /// iteration count has grown by half since the last rebuild).
  PressureSolver(int nx, int ny, int nz, double rel_tol, int max_iter, int relax_type,
                 int setup_interval);
  ~PressureSolver();
  PressureSolver(const PressureSolver&) = delete;
  PressureSolver& operator=(const PressureSolver&) = delete;

  /// Solve A x = b; `coeffs` holds kStencil values per cell (cell-major), x is the initial
  /// guess on entry. Returns false when hypre did not converge.
  bool solve(const std::vector<double>& coeffs, const std::vector<double>& rhs,
             std::vector<double>& x, int& iterations, double& rel_residual);

 private:
  struct Impl;
  Impl* impl_;
};

}  // namespace uwb::fluid
