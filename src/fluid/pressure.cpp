#include "uwblast/fluid/pressure.hpp"

#include <HYPRE_struct_ls.h>
#include <mpi.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>

#include "pressure_pcg.hpp"
#include "uwblast/core/error.hpp"
#include "uwblast/parallel/comm.hpp"

namespace uwb::fluid {

namespace {
// hypre once, after MPI and finalised before it (atexit runs in reverse order).
void ensure_hypre() {
  static bool initialised = false;
  if (initialised) return;
  par::ensure_mpi();
  HYPRE_Init();
  initialised = true;
  std::atexit([] {
    int fin = 0;
    MPI_Finalized(&fin);
    if (!fin) HYPRE_Finalize();
  });
}
}  // namespace

struct PressureSolver::Impl {
  par::Comm comm = par::Comm::self();
  HYPRE_StructGrid grid{};
  HYPRE_StructStencil stencil{};
  HYPRE_StructMatrix A{};
  HYPRE_StructVector b{}, x{};
  HYPRE_Int lo[3]{}, hi[3]{};
  HYPRE_Int entries[kStencil]{0, 1, 2, 3};
  PressureSolverOptions opt;
  HYPRE_StructSolver pcg{}, pfmg{};
  int since_setup = 0, last_iter = 0, iter_after_setup = 0;
  std::vector<double> setup_coeffs;  // the matrix the hierarchy was built from
  bool restored = false;             // build the hierarchy from setup_coeffs at the next solve
  void setup();
};

// A new PCG with a PFMG hierarchy built from the matrix A holds now.
void PressureSolver::Impl::setup() {
  if (pcg) HYPRE_StructPFMGDestroy(pfmg), HYPRE_StructPCGDestroy(pcg);
  pcg = create_exact_pcg();  // the same bits on any rank count
  HYPRE_StructPCGSetMaxIter(pcg, opt.max_iter);
  HYPRE_StructPCGSetTwoNorm(pcg, 1);
  HYPRE_StructPCGSetRelChange(pcg, 0);
  HYPRE_StructPFMGCreate(comm.raw(), &pfmg);
  HYPRE_StructPFMGSetMaxIter(pfmg, 1);
  HYPRE_StructPFMGSetTol(pfmg, 0.0);
  HYPRE_StructPFMGSetZeroGuess(pfmg);
  HYPRE_StructPFMGSetRAPType(pfmg, opt.rap_type);
  HYPRE_StructPFMGSetRelaxType(pfmg, opt.relax_type);
  HYPRE_StructPFMGSetNumPreRelax(pfmg, 1);
  HYPRE_StructPFMGSetNumPostRelax(pfmg, 1);
  HYPRE_StructPFMGSetSkipRelax(pfmg, opt.skip_relax);
  HYPRE_StructPCGSetPrecond(pcg, HYPRE_StructPFMGSolve, HYPRE_StructPFMGSetup, pfmg);
  HYPRE_StructPCGSetup(pcg, A, b, x);
}

PressureSolver::PressureSolver(const par::Comm& comm, const par::IndexBox& own,
                               PressureSolverOptions options)
    : impl_(new Impl) {
  ensure_hypre();
  auto& m = *impl_;
  m.comm = comm;
  m.opt = options;
  m.opt.setup_interval = std::max(1, m.opt.setup_interval);
  for (int d = 0; d < 3; ++d) m.lo[d] = own.lo[d], m.hi[d] = own.hi[d] - 1;  // hypre: inclusive
  HYPRE_StructGridCreate(comm.raw(), 3, &m.grid);
  HYPRE_StructGridSetExtents(m.grid, m.lo, m.hi);
  HYPRE_StructGridAssemble(m.grid);
  HYPRE_StructStencilCreate(3, kStencil, &m.stencil);
  const HYPRE_Int off[kStencil][3] = {{0, 0, 0}, {-1, 0, 0}, {0, -1, 0}, {0, 0, -1}};
  for (int e = 0; e < kStencil; ++e)
    HYPRE_StructStencilSetElement(m.stencil, e, const_cast<HYPRE_Int*>(off[e]));
  HYPRE_StructMatrixCreate(comm.raw(), m.grid, m.stencil, &m.A);
  HYPRE_StructMatrixSetSymmetric(m.A, 1);
  HYPRE_StructMatrixInitialize(m.A);
  HYPRE_StructVectorCreate(comm.raw(), m.grid, &m.b);
  HYPRE_StructVectorCreate(comm.raw(), m.grid, &m.x);
  HYPRE_StructVectorInitialize(m.b);
  HYPRE_StructVectorInitialize(m.x);
}

PressureSolver::~PressureSolver() {
  auto& m = *impl_;
  if (m.pcg) HYPRE_StructPFMGDestroy(m.pfmg), HYPRE_StructPCGDestroy(m.pcg);
  HYPRE_StructVectorDestroy(m.x);
  HYPRE_StructVectorDestroy(m.b);
  HYPRE_StructMatrixDestroy(m.A);
  HYPRE_StructStencilDestroy(m.stencil);
  HYPRE_StructGridDestroy(m.grid);
  delete impl_;
}

bool PressureSolver::solve(const std::vector<double>& coeffs, const std::vector<double>& rhs,
                           std::vector<double>& x, double abs_tol, int& iterations,
                           double& residual, bool keep_preconditioner) {
  auto& m = *impl_;
  ExactSum b2_sum;
  for (double v : rhs) b2_sum += v * v;
  const double b2 = m.comm.sum(b2_sum);
  // A zero initial guess that already meets the tolerance needs no iteration (PCG would do one).
  // Every rank must take the same branch: the guess is zero only if it is zero on all.
  bool zero_guess = true;
  for (double v : x) zero_guess = zero_guess && v == 0;
  zero_guess = m.comm.min(zero_guess ? 1.0 : 0.0) > 0;
  if (zero_guess && std::sqrt(b2) <= abs_tol) {
    iterations = 0, residual = std::sqrt(b2);
    return true;
  }
  const bool rebuild = !(m.pcg || m.restored) ||
                       (!keep_preconditioner && (m.since_setup >= m.opt.setup_interval ||
                                                 m.last_iter > 1.5 * m.iter_after_setup + 2));
  if (m.restored && !rebuild) {
    // After a restart: the hierarchy of the saved run, from the matrix it was built from.
    HYPRE_StructMatrixSetBoxValues(m.A, m.lo, m.hi, kStencil, m.entries, m.setup_coeffs.data());
    HYPRE_StructMatrixAssemble(m.A);
    m.setup();
  }
  m.restored = false;
  HYPRE_StructMatrixSetBoxValues(m.A, m.lo, m.hi, kStencil, m.entries,
                                 const_cast<double*>(coeffs.data()));
  HYPRE_StructMatrixAssemble(m.A);
  HYPRE_StructVectorSetBoxValues(m.b, m.lo, m.hi, const_cast<double*>(rhs.data()));
  HYPRE_StructVectorSetBoxValues(m.x, m.lo, m.hi, x.data());
  HYPRE_StructVectorAssemble(m.b);
  HYPRE_StructVectorAssemble(m.x);

  // The hierarchy (PFMG coarse operators) is rebuilt every `setup_interval` solves or when the
  // iteration count has grown by half since the last rebuild; in between, the lagged
  // preconditioner (new fine-grid matrix, old coarse grids) is still symmetric positive definite.
  if (rebuild) {
    m.setup();
    m.setup_coeffs = coeffs;
    m.since_setup = 0;
  }
  // Absolute criterion only: ||r||_2 <= abs_tol (hypre: <r,r> <= max(r_tol^2 <b,b>, a_tol^2)).
  HYPRE_StructPCGSetTol(m.pcg, 0.0);
  HYPRE_StructPCGSetAbsoluteTol(m.pcg, abs_tol);
  HYPRE_StructPCGSolve(m.pcg, m.A, m.b, m.x);
  HYPRE_Int it = 0;
  double rel = 0;
  HYPRE_StructPCGGetNumIterations(m.pcg, &it);
  HYPRE_StructPCGGetFinalRelativeResidualNorm(m.pcg, &rel);
  HYPRE_ClearAllErrors();
  if (!keep_preconditioner) {
    if (m.since_setup == 0) m.iter_after_setup = it;
    m.last_iter = it;
    ++m.since_setup;
  }
  iterations = it;
  residual = rel * std::sqrt(b2);
  HYPRE_StructVectorGetBoxValues(m.x, m.lo, m.hi, x.data());
  return residual <= 10 * abs_tol || it < m.opt.max_iter;
}

PressureSolver::SetupState PressureSolver::setup_state() const {
  const auto& m = *impl_;
  return {m.since_setup, m.last_iter, m.iter_after_setup,
          m.pcg || m.restored ? m.setup_coeffs : std::vector<double>{}};
}

void PressureSolver::restore(SetupState state) {
  auto& m = *impl_;
  m.since_setup = int(state.since_setup), m.last_iter = int(state.last_iter);
  m.iter_after_setup = int(state.iter_after_setup);
  m.restored = !state.coeffs.empty();
  m.setup_coeffs = std::move(state.coeffs);
  if (m.pcg) HYPRE_StructPFMGDestroy(m.pfmg), HYPRE_StructPCGDestroy(m.pcg);
  m.pcg = nullptr, m.pfmg = nullptr;
}

}  // namespace uwb::fluid
