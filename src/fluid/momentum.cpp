// Momentum predictor on the MAC faces (form A of the volume-averaged equations):
//   u* = [u^n + dt (-(u.grad)u + nu lap u + g + S/(eps rho))] / (1 + dt K/(eps rho))
// with second-order upwind (minmod-limited MUSCL) advection, explicit viscosity (mixture mu / rho
// at the face) and the particle drag coefficient K implicit. beta = dt / (rho (1 + dt K/(eps rho)))
// is the face's pressure-correction coefficient, u^{n+1} = u* - beta grad p.
#include <algorithm>

#include "uwblast/core/parallel_for.hpp"
#include "uwblast/fluid/solver.hpp"

namespace uwb::fluid {

namespace {
inline double minmod(double a, double b) {
  return a * b <= 0 ? 0.0 : (a > 0 ? std::min(a, b) : std::max(a, b));
}

// Advective derivative du/dx at a node with speed a, second-order upwind with minmod-limited
// MUSCL states (first order at extrema). um, up: the first neighbours; outer: the second
// neighbour on the upwind side (u_{-2} for a > 0, u_{+2} otherwise); zero gradient where a
// neighbour is missing. The stencil s carries the inverse spacings to the first neighbours and
// their ratios (precomputed: no division here).
inline double muscl_derivative(double a, double outer, double um, double u0, double up,
                               const Spacing& s) {
  const double sm = (u0 - um) * s.inv_m, sp = (up - u0) * s.inv_p;
  const double phi0 = minmod(sm, sp);
  if (a > 0) return sm + 0.5 * (s.p_over_m * phi0 - minmod((um - outer) * s.inv_m, sm));
  return sp - 0.5 * (minmod(sp, (outer - up) * s.inv_p) - s.m_over_p * phi0);
}

// The tangential velocity vanishes at walls and at an inlet (normal inflow only).
inline bool no_slip(Boundary b) {
  return b == Boundary::Wall || b == Boundary::VelocityInlet;
}

// Second difference of u at a node with neighbours um, up (raw values or wall ghosts).
inline double second_difference(double um, double u0, double up, const Spacing& s) {
  return ((up - u0) * s.inv_p - (u0 - um) * s.inv_m) * s.inv_mid;
}
}  // namespace

void Solver::predict_momentum(double dt) {
  predict_momentum_axis<0>(dt);
  predict_momentum_axis<1>(dt);
  predict_momentum_axis<2>(dt);
  exchange_faces(f_.ustar);
  exchange_faces(f_.beta);
}

// One velocity component; the axes are template parameters so that the index arithmetic of the
// stencil folds into constants. Each face writes only its own u* and beta.
template <int D>
void Solver::predict_momentum_axis(double dt) {
  constexpr int E1 = D == 0 ? 1 : 0, E2 = D == 2 ? 1 : 2;  // the other axes, ascending
  const std::size_t cst[3] = {1, std::size_t(nx_), std::size_t(nx_) * ny_};
  const int n_d = grid_.n(D);
  const auto& u = f_.uf[D];
  const auto& open = f_.open[D];
  auto& us = f_.ustar[D];
  auto& beta = f_.beta[D];
  const double g_d = par_.gravity[D];
  const RunBox run = run_faces(D);  // exchange_faces fills the rest
  parallel_for_rows(m_.fn[D][0], m_.fn[D][1], m_.fn[D][2], [&](int j, int k) {
    if (!run.has_row(j, k)) return;
    std::size_t f = face_index(D, run.lo[0], j, k);
    for (int i = run.lo[0]; i < run.hi[0]; ++i, ++f) {
      if (open[f] != kFaceOpen) {  // closed: zero; inlet: the inflow, not corrected
        us[f] = open[f] == kFaceInlet ? u[f] : 0.0, beta[f] = 0;
        continue;
      }
      const int ijk[3] = {i, j, k};
      const int id = ijk[D];
      // The cells on either side of the face (one of them absent on a boundary face).
      const bool has_m = id > 0, has_p = id < n_d;
      const std::size_t cp =
          grid_.index(std::min(i, nx_ - 1), std::min(j, ny_ - 1), std::min(k, nz_ - 1));
      const std::size_t cm = has_p ? cp - cst[D] : cp;
      const std::size_t cA = has_m ? cm : cp, cB = has_p ? cp : cm;
      const double rho_f = 0.5 * (f_.rho[cA] + f_.rho[cB]);
      const double mu_f = 0.5 * (f_.mu[cA] + f_.mu[cB]);
      const double eps_f = 0.5 * (f_.eps[cA] + f_.eps[cB]);
      const double K_f = 0.5 * (f_.K[cA] + f_.K[cB]);
      const double S_f = 0.5 * (f_.S[cA][D] + f_.S[cB][D]);
      const double u0 = u[f];
      double adv = 0, lap = 0;
      momentum_along<D>(f, id, has_m, has_p, adv, lap);
      momentum_across<D, E1>(f, ijk, has_m, has_p, adv, lap);
      momentum_across<D, E2>(f, ijk, has_m, has_p, adv, lap);
      const double inv_rho = 1 / rho_f, inv_er = inv_rho / eps_f;
      const double inv_denom = 1 / (1 + dt * K_f * inv_er);
      us[f] = (u0 + dt * (-adv + mu_f * inv_rho * lap + g_d + S_f * inv_er)) * inv_denom;
      beta[f] = dt * inv_rho * inv_denom;
    }
  });
}

// Advection and viscosity of u_D along D at face f: the neighbouring D-faces (zero gradient
// where missing or closed).
template <int D>
inline void Solver::momentum_along(std::size_t f, int id, bool has_m, bool has_p, double& adv,
                                   double& lap) const {
  const auto& u = f_.uf[D];
  const auto& open = f_.open[D];
  const int n_d = grid_.n(D);
  const double u0 = u[f];
  const Spacing& s = m_.face_spacing[D][id];
  const std::size_t st = m_.face_stride[D];
  const double um = has_m ? u[f - st] : u0, up = has_p ? u[f + st] : u0;
  const double am = has_m && open[f - st] ? um : u0;
  const double ap = has_p && open[f + st] ? up : u0;
  double outer;
  if (u0 > 0)
    outer = id >= 2 && open[f - 2 * st] ? u[f - 2 * st] : am;
  else
    outer = id + 2 <= n_d && open[f + 2 * st] ? u[f + 2 * st] : ap;
  adv += u0 * muscl_derivative(u0, outer, am, u0, ap, s);
  lap += second_difference(um, u0, up, s);
}

// Across the other axis E: the transverse velocity averaged from the E-faces of the two cells,
// upwind derivative; ghost values at the domain boundary (wall: -u0, symmetry/outlet: u0).
template <int D, int E>
inline void Solver::momentum_across(std::size_t f, const int (&ijk)[3], bool has_m, bool has_p,
                                    double& adv, double& lap) const {
  const auto& u = f_.uf[D];
  const auto& open = f_.open[D];
  const double u0 = u[f];
  const int id = ijk[D];
  const int je = ijk[E], n_e = grid_.n(E);
  const std::size_t est = E == 0 ? 1 : E == 1 ? m_.fn[E][0] : m_.fn[E][0] * m_.fn[E][1];
  // E-faces below the two cells (the cells' coordinates are the face's, with the D-coordinate
  // id-1 or id), and the ones above them (+est).
  int ca[3] = {ijk[0], ijk[1], ijk[2]}, cb[3] = {ijk[0], ijk[1], ijk[2]};
  ca[D] = has_m ? id - 1 : id;
  cb[D] = has_p ? id : id - 1;
  const auto& ue = f_.uf[E];
  const std::size_t fA = face_index(E, ca[0], ca[1], ca[2]),
                    fB = face_index(E, cb[0], cb[1], cb[2]);
  const double v = 0.25 * (ue[fA] + ue[fA + est] + ue[fB] + ue[fB + est]);
  // Advection sees zero gradient at walls and closed faces (no flux there); viscosity sees the
  // no-slip ghost -u0 (wall) or the free-slip ghost u0.
  const Spacing& s = m_.cell_spacing[E][je];
  const std::size_t st = E == 0   ? 1
                         : E == 1 ? std::size_t(m_.fn[D][0])
                                  : std::size_t(m_.fn[D][0]) * m_.fn[D][1];
  double um, up, am, ap;
  if (je > 0) {
    um = u[f - st];
    am = open[f - st] ? um : u0;
  } else {
    um = no_slip(par_.boundary[2 * E]) ? -u0 : u0, am = u0;
  }
  if (je < n_e - 1) {
    up = u[f + st];
    ap = open[f + st] ? up : u0;
  } else {
    up = no_slip(par_.boundary[2 * E + 1]) ? -u0 : u0, ap = u0;
  }
  double outer;
  if (v > 0)
    outer = je >= 2 && open[f - 2 * st] ? u[f - 2 * st] : am;
  else
    outer = je + 2 <= n_e - 1 && open[f + 2 * st] ? u[f + 2 * st] : ap;
  adv += v * muscl_derivative(v, outer, am, u0, ap, s);
  lap += second_difference(um, u0, up, s);
}

}  // namespace uwb::fluid
