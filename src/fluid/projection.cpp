// Pressure projection with the gas compressibility (per cell, volume V, faces f of area A):
//   eps kappa V (p - p^n)/dt + sum_f eps_f A_f (u*_f - beta_f grad_f p) + V deps/dt = 0,
// a symmetric positive definite 7-point system (the outlet faces are Dirichlet at h/2) solved
// by hypre; then u_f = u*_f - beta_f grad_f p.
#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "uwblast/core/error.hpp"
#include "uwblast/fluid/pressure.hpp"
#include "uwblast/fluid/solver.hpp"

namespace uwb::fluid {

namespace {
// (1 - r^{-1/g}) / (r - 1) times g: the secant of the adiabat's volume change in units of the
// tangent; a series near r = 1 (error below 1e-12 for |r - 1| < 1e-3), where the closed form
// loses its digits and costs a pow.
double secant_factor(double r, double g) {
  const double x = r - 1, a = 1 / g;
  if (std::abs(x) < 1e-3)
    return 1 - x * (a + 1) / 2 * (1 - x * (a + 2) / 3 * (1 - x * (a + 3) / 4));
  return g * (1 - std::pow(r, -a)) / x;
}
}  // namespace

void Solver::project(double dt) {
  const std::size_t nc = grid_.cells();
  constexpr int S = PressureSolver::kStencil;
  auto& coeffs = coeffs_;  // sized once; every entry is rewritten below
  if (coeffs.size() != nc * S) coeffs.assign(nc * S, 0.0);
  auto& rhs = work_;
  const double p_top = par_.p_atm + par_.gauge_pressure;
  // Secant compressibility: the adiabatic volume change of the gas over the step,
  // V_g [1 - (p^n/p*)^{1/gamma}], linearised about the pressure p* extrapolated from the last
  // step instead of the tangent at p^n (which under-expands a fast-expanding bubble).
  const double ratio_dt = dt_prev_ > 0 ? dt / dt_prev_ : 0.0;
  // The burn's heat of this step goes to the charge gas by volume; at constant pressure a
  // joule expands it by (gamma - 1) / (gamma p). Heated cells keep the tangent kappa: their
  // pressure change is not adiabatic, so the adiabat's secant does not apply (with it a rigid
  // box would over-predict the pressure rise).
  double heat_weight = 0;
  if (heat_step_ > 0)
    for (int k = 0; k < nz_; ++k)
      for (int j = 0; j < ny_; ++j)
        for (int i = 0; i < nx_; ++i) {
          const std::size_t c = grid_.index(i, j, k);
          if (!solid_[c])
            heat_weight += tag_[c] * (1 - alpha_[c]) * eps_[c] * grid_.volume(i, j, k);
        }
  const double heat_per_volume = heat_weight > 0 ? heat_step_ / (heat_weight * dt) : 0.0;  // W/m^3
  const double g_charge = par_.charge.gamma;
  for (std::size_t c = 0; c < nc; ++c) {
    kappa_sec_[c] = kappa_[c];
    if (heat_per_volume > 0 && tag_[c] > 0 && alpha_[c] < 1) continue;
    if (kappa_[c] == 0 || ratio_dt == 0) continue;
    const double pn = std::max(p_[c], kPressureFloor);
    const double r = std::clamp(1 + ratio_dt * (p_[c] - p_old_[c]) / pn, 0.5, 2.0);
    const double tc = tag_[c];
    const double g = 1.0 / (tc / par_.charge.gamma + (1 - tc) / par_.air.gamma);
    kappa_sec_[c] = kappa_[c] * secant_factor(r, g);
  }
  p_old_ = p_;
  // The diagonal's storage term and the source of each cell, then the faces of each axis add
  // their coefficients to the cells on either side (in the order -x, +x, -y, +y, -z, +z).
  for (int k = 0; k < nz_; ++k)
    for (int j = 0; j < ny_; ++j)
      for (int i = 0; i < nx_; ++i) {
        const std::size_t c = grid_.index(i, j, k);
        double* a = &coeffs[c * S];
        if (solid_[c]) {
          a[0] = 1, rhs[c] = p_[c];
          continue;
        }
        const double V = grid_.volume(i, j, k);
        const double diag = eps_[c] * kappa_sec_[c] * V / dt;
        a[0] = diag;
        rhs[c] = diag * p_[c] - V * (eps_[c] - eps_old_[c]) / dt;  // deps/dt after the clip
        if (heat_per_volume > 0 && tag_[c] > 0 && alpha_[c] < 1)
          rhs[c] += (g_charge - 1) / (g_charge * std::max(p_[c], kPressureFloor)) *
                    heat_per_volume * tag_[c] * (1 - alpha_[c]) * eps_[c] * V;
      }
  assemble_faces<0>(p_top);
  assemble_faces<1>(p_top);
  assemble_faces<2>(p_top);
  // Solve for the increment dp = p - p^n: the residual of p^n is the right-hand side, so the
  // tolerance measures the flow's imbalance, not the size of p itself.
  const std::size_t cst[3] = {1, std::size_t(nx_), std::size_t(nx_) * ny_};
  for (int k = 0; k < nz_; ++k)
    for (int j = 0; j < ny_; ++j)
      for (int i = 0; i < nx_; ++i) {
        const std::size_t c = grid_.index(i, j, k);
        const double* a = &coeffs[c * S];
        double ap = a[0] * p_[c];
        if (i > 0) ap += a[1] * p_[c - 1];
        if (i < nx_ - 1) ap += coeffs[(c + 1) * S + 1] * p_[c + 1];
        if (j > 0) ap += a[2] * p_[c - cst[1]];
        if (j < ny_ - 1) ap += coeffs[(c + cst[1]) * S + 2] * p_[c + cst[1]];
        if (k > 0) ap += a[3] * p_[c - cst[2]];
        if (k < nz_ - 1) ap += coeffs[(c + cst[2]) * S + 3] * p_[c + cst[2]];
        rhs[c] -= ap;
      }
  // Initial guess: the last increment, scaled to this step (the pressure changes smoothly in
  // time; a zero guess otherwise). The residual is a volume flux (m^3/s); the tolerance bounds
  // ||r dt||_2 / ||V||_2, the RMS volume strain per step on a uniform grid.
  if (par_.pressure_warm_start && dt_prev_ > 0)
    for (std::size_t c = 0; c < nc; ++c) q_[c] = ratio_dt * dp_prev_[c];
  else
    std::fill(q_.begin(), q_.end(), 0.0);
  int it = 0;
  double res = 0;
  const bool ok =
      psolve_->solve(coeffs, rhs, q_, par_.pressure_strain_tol * volume_norm_ / dt, it, res);
  for (std::size_t c = 0; c < nc; ++c) p_[c] += q_[c];
  dp_prev_ = q_;
  info_.pressure_iterations = it, info_.pressure_residual = res * dt / volume_norm_;
  if (!ok)
    throw Error(
        fmt::format("fluid: pressure solve did not converge at t = {:.6g} s ({} iterations, "
                    "RMS volume strain {:.3g} against {:.3g})",
                    time_, it, info_.pressure_residual, par_.pressure_strain_tol));
  correct_velocity<0>(p_top);
  correct_velocity<1>(p_top);
  correct_velocity<2>(p_top);
}

// The D-faces' part of the Helmholtz matrix: each open face couples the cells on either side
// with eps_f A beta_f / dc and carries the flux eps_f A u*_f; an outlet face is Dirichlet
// (p_top at the face), an inlet face (beta = 0, u* = the inflow) a known flux. Every stored
// off-diagonal entry along D (the -D entry of the cell above the face) is written, 0 across closed
// faces.
template <int D>
void Solver::assemble_faces(double p_top) {
  constexpr int S = PressureSolver::kStencil;
  constexpr int E1 = (D + 1) % 3, E2 = (D + 2) % 3;
  const std::size_t cst = D == 0 ? 1 : D == 1 ? std::size_t(nx_) : std::size_t(nx_) * ny_;
  const int n = grid_.n(D);
  const auto& open = open_[D];
  auto& rhs = work_;
  for (int k = 0; k < fn_[D][2]; ++k)
    for (int j = 0; j < fn_[D][1]; ++j) {
      std::size_t f = face_index(D, 0, j, k);
      for (int i = 0; i < fn_[D][0]; ++i, ++f) {
        const int ijk[3] = {i, j, k};
        const int id = ijk[D];
        const std::size_t cp =
            grid_.index(std::min(i, nx_ - 1), std::min(j, ny_ - 1), std::min(k, nz_ - 1));
        const std::size_t cm = id < n ? cp - cst : cp;  // the cells below and above the face
        const bool boundary = id == 0 || id == n;
        if (!open[f]) {
          if (id < n) coeffs_[cp * S + 1 + D] = 0;
          continue;
        }
        const double A = h_[E1][ijk[E1]] * h_[E2][ijk[E2]];
        const std::size_t c_in = id == 0 ? cp : cm;  // the one cell of a boundary face
        const double eps_f = boundary ? eps_[c_in] : 0.5 * (eps_[cm] + eps_[cp]);
        const double coef = eps_f * A * beta_[D][f] * inv_dc_[D][id];
        const double flux = eps_f * A * ustar_[D][f];  // along +D
        if (boundary) {
          coeffs_[c_in * S] += coef;
          if (id == 0) coeffs_[c_in * S + 1 + D] = 0;
          rhs[c_in] += id == 0 ? flux : -flux;
          rhs[c_in] += coef * p_top;
          continue;
        }
        coeffs_[cm * S] += coef, coeffs_[cp * S] += coef;
        coeffs_[cp * S + 1 + D] = -coef;
        rhs[cm] -= flux, rhs[cp] += flux;
      }
    }
}

// u = u* - beta grad p on the open D-faces (outlet faces against p_top at the face).
template <int D>
void Solver::correct_velocity(double p_top) {
  const std::size_t cst = D == 0 ? 1 : D == 1 ? std::size_t(nx_) : std::size_t(nx_) * ny_;
  const int n = grid_.n(D);
  const auto& open = open_[D];
  auto& u = uf_[D];
  for (int k = 0; k < fn_[D][2]; ++k)
    for (int j = 0; j < fn_[D][1]; ++j) {
      std::size_t f = face_index(D, 0, j, k);
      for (int i = 0; i < fn_[D][0]; ++i, ++f) {
        if (!open[f]) {
          u[f] = 0;
          continue;
        }
        const int ijk[3] = {i, j, k};
        const int id = ijk[D];
        const std::size_t cp =
            grid_.index(std::min(i, nx_ - 1), std::min(j, ny_ - 1), std::min(k, nz_ - 1));
        const double pm = id == 0 ? p_top : id == n ? p_[cp] : p_[cp - cst];
        const double pp = id == 0 ? p_[cp] : id == n ? p_top : p_[cp];
        u[f] = ustar_[D][f] - beta_[D][f] * (pp - pm) * inv_dc_[D][id];
      }
    }
}

}  // namespace uwb::fluid
