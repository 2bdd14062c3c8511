// Momentum predictor on the MAC faces (form A of the volume-averaged equations):
//   u* = [u^n + dt (-(u.grad)u + nu lap u + g + S/(eps rho))] / (1 + dt K/(eps rho))
// with second-order upwind (minmod-limited MUSCL) advection, explicit viscosity (mixture mu / rho
// at the face) and the particle drag coefficient K implicit. beta = dt / (rho (1 + dt K/(eps rho)))
// is the face's pressure-correction coefficient, u^{n+1} = u* - beta grad p.
#include <algorithm>

#include "uwblast/fluid/solver.hpp"

namespace uwb::fluid {

namespace {
inline double minmod(double a, double b) {
  return a * b <= 0 ? 0.0 : (a > 0 ? std::min(a, b) : std::max(a, b));
}

// Advective derivative du/dx at a node with speed a, second-order upwind with minmod-limited
// MUSCL states (first order at extrema): values at offsets -2..+2 (zero gradient where a
// neighbour is missing), hm / hp the spacings to the first neighbours.
inline double muscl_derivative(double a, double umm, double um, double u0, double up, double upp,
                               double hm, double hp) {
  const double sm = (u0 - um) / hm, sp = (up - u0) / hp;
  const double phi0 = minmod(sm, sp);
  if (a > 0) {
    const double phim = minmod((um - umm) / hm, sm);
    return ((u0 + 0.5 * hp * phi0) - (um + 0.5 * hm * phim)) / hm;
  }
  const double phip = minmod(sp, (upp - up) / hp);
  return ((up - 0.5 * hp * phip) - (u0 - 0.5 * hm * phi0)) / hp;
}
}  // namespace

void Solver::predict_momentum(double dt) {
  const std::size_t cst[3] = {1, std::size_t(nx_), std::size_t(nx_) * ny_};
  for (int d = 0; d < 3; ++d) {
    const int n_d = grid_.n(d);
    const std::size_t fst[3] = {1, std::size_t(fn_[d][0]), std::size_t(fn_[d][0]) * fn_[d][1]};
    const auto& u = uf_[d];
    auto& us = ustar_[d];
    auto& beta = beta_[d];
    const double g_d = par_.gravity[d];
    for (int k = 0; k < fn_[d][2]; ++k)
      for (int j = 0; j < fn_[d][1]; ++j)
        for (int i = 0; i < fn_[d][0]; ++i) {
          const std::size_t f = face_index(d, i, j, k);
          if (!open_[d][f]) {
            us[f] = 0, beta[f] = 0;
            continue;
          }
          const int ijk[3] = {i, j, k};
          const int id = ijk[d];
          // The cells on either side of the face (one of them absent on a boundary face).
          const bool has_m = id > 0, has_p = id < n_d;
          const std::size_t cp =
              grid_.index(std::min(i, nx_ - 1), std::min(j, ny_ - 1), std::min(k, nz_ - 1));
          const std::size_t cm = has_p ? cp - cst[d] : cp;
          const std::size_t cA = has_m ? cm : cp, cB = has_p ? cp : cm;
          const double rho_f = 0.5 * (rho_[cA] + rho_[cB]);
          const double mu_f = 0.5 * (mu_[cA] + mu_[cB]);
          const double eps_f = 0.5 * (eps_[cA] + eps_[cB]);
          const double K_f = 0.5 * (K_[cA] + K_[cB]);
          const double S_f = 0.5 * (S_[cA][d] + S_[cB][d]);
          const double u0 = u[f];
          double adv = 0, lap = 0;
          // Along d: neighbouring d-faces (zero gradient where missing).
          {
            const double um = has_m ? u[f - fst[d]] : u0, up = has_p ? u[f + fst[d]] : u0;
            const double hm = has_m ? h_[d][id - 1] : h_[d][id],
                         hp = has_p ? h_[d][id] : h_[d][id - 1];
            const double am = has_m && open_[d][f - fst[d]] ? um : u0;
            const double ap = has_p && open_[d][f + fst[d]] ? up : u0;
            const double amm =
                id >= 2 && am != u0 && open_[d][f - 2 * fst[d]] ? u[f - 2 * fst[d]] : am;
            const double app =
                id + 2 <= n_d && ap != u0 && open_[d][f + 2 * fst[d]] ? u[f + 2 * fst[d]] : ap;
            adv += u0 * muscl_derivative(u0, amm, am, u0, ap, app, hm, hp);
            lap += ((up - u0) / hp - (u0 - um) / hm) / (0.5 * (hm + hp));
          }
          // Across the other axes e: the transverse velocity averaged from the e-faces of the
          // two cells, upwind derivative; ghost values at the domain boundary (wall: -u0,
          // symmetry/outlet: u0).
          for (int e = 0; e < 3; ++e) {
            if (e == d) continue;
            const int je = ijk[e], n_e = grid_.n(e);
            const std::size_t est[3] = {1, std::size_t(fn_[e][0]),
                                        std::size_t(fn_[e][0]) * fn_[e][1]};
            // e-faces below the two cells (the cells' coordinates are the face's, with the
            // d-coordinate id-1 or id), and the ones above them (+est[e]).
            int ca[3] = {i, j, k}, cb[3] = {i, j, k};
            ca[d] = has_m ? id - 1 : id;
            cb[d] = has_p ? id : id - 1;
            const auto& ue = uf_[e];
            const std::size_t fA = face_index(e, ca[0], ca[1], ca[2]),
                              fB = face_index(e, cb[0], cb[1], cb[2]);
            const double v = 0.25 * (ue[fA] + ue[fA + est[e]] + ue[fB] + ue[fB + est[e]]);
            // Advection sees zero gradient at walls and closed faces (no flux there); viscosity
            // sees the no-slip ghost -u0 (wall) or the free-slip ghost u0.
            double um, up, dm, dp, am, ap;
            if (je > 0) {
              um = u[f - fst[e]], dm = dc_[e][je];
              am = open_[d][f - fst[e]] ? um : u0;
            } else {
              um = par_.boundary[2 * e] == Boundary::Wall ? -u0 : u0, dm = h_[e][0], am = u0;
            }
            if (je < n_e - 1) {
              up = u[f + fst[e]], dp = dc_[e][je + 1];
              ap = open_[d][f + fst[e]] ? up : u0;
            } else {
              up = par_.boundary[2 * e + 1] == Boundary::Wall ? -u0 : u0, dp = h_[e][n_e - 1],
              ap = u0;
            }
            const double amm =
                je >= 2 && am != u0 && open_[d][f - 2 * fst[e]] ? u[f - 2 * fst[e]] : am;
            const double app =
                je + 2 <= n_e - 1 && ap != u0 && open_[d][f + 2 * fst[e]] ? u[f + 2 * fst[e]] : ap;
            adv += v * muscl_derivative(v, amm, am, u0, ap, app, dm, dp);
            lap += ((up - u0) / dp - (u0 - um) / dm) / (0.5 * (dm + dp));
          }
          const double er = eps_f * rho_f;
          const double denom = 1 + dt * K_f / er;
          us[f] = (u0 + dt * (-adv + mu_f / rho_f * lap + g_d + S_f / er)) / denom;
          beta[f] = dt / (rho_f * denom);
        }
  }
}

}  // namespace uwb::fluid
