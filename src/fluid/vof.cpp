// Interface advection: the directionally split conservative VOF scheme of Weymouth & Yue
// (J. Comput. Phys. 229, 2010, 2853-2865) with a 1D THINC reconstruction of the swept flux
// (Xiao, Honma & Kono, Int. J. Numer. Meth. Fluids 48, 2005, 1023-1040).
// Per sweep d, with q = eps alpha and the superficial face velocity U = eps_f u_f:
//   q <- q - (F_{+} - F_{-})/V + alpha_c dt (U_{+} A - U_{-} A)/V,  alpha_c = H(alpha^n - 1/2),
// which keeps alpha bounded for Courant numbers < 1/2; the dilatation terms are removed after
// the last sweep, so the water volume is conserved to round-off. The charge-gas tag is carried
// with the gas flux (U A dt - F) by upwind fluxes.
#include <algorithm>
#include <cmath>

#include "uwblast/core/parallel_for.hpp"
#include "uwblast/fluid/solver.hpp"

namespace uwb::fluid {

namespace {
// log(cosh(x)) without overflow.
inline double log_cosh(double x) {
  x = std::abs(x);
  return x + std::log1p(std::exp(-2 * x)) - M_LN2;
}

// Water fraction of the part [s0, s1] (0 <= s0 < s1 <= 1, in cell units) of a donor cell with
// mean a and neighbours am (lower), ap (upper) along the sweep.
inline double swept_fraction(double a, double am, double ap, double s0, double s1, double beta) {
  constexpr double tiny = 1e-6;
  // Upwind where the profile is not monotone, and for a swept length too short to resolve
  // (1 - cfl rounds to 1).
  if (a < tiny || a > 1 - tiny || (ap - a) * (a - am) <= 0 || s1 - s0 < 1e-9) return a;
  const double g = ap > am ? 1.0 : -1.0;
  // H(s) = (1 + g tanh(beta (s - s_c))) / 2 with mean a over [0, 1]:
  const double K = std::exp((2 * a - 1) * beta * g);
  const double eb = std::exp(beta), emb = 1.0 / eb;
  const double t = (eb - K) / (K - emb);
  const double sc = std::log(t) / (2 * beta);
  const double integral =
      0.5 * (s1 - s0) + g / (2 * beta) * (log_cosh(beta * (s1 - sc)) - log_cosh(beta * (s0 - sc)));
  return std::clamp(integral / (s1 - s0), 0.0, 1.0);
}
}  // namespace

void Solver::advect_vof(double dt) {
  auto& q = f_.q;
  auto& acut = f_.work;  // alpha_c of W&Y, fixed during the sweeps
  parallel_for_range(grid_.cells(), [&](std::size_t c) {
    q[c] = f_.eps_old[c] * f_.alpha[c];  // eps already holds eps^{n+1} (step())
    acut[c] = f_.alpha[c] >= 0.5 ? 1.0 : 0.0;
    f_.gas_old[c] = f_.eps_old[c] * (1 - f_.alpha[c]);
    f_.inv_eps_old[c] = 1 / f_.eps_old[c];
  });
  // Sweep order alternates between x, y, z and z, y, x (Strang-like symmetry over two steps).
  // Each sweep's fluxes read two cells upwind: the ghosts' q is refreshed after each.
  if (sweep_order_ == 0)
    vof_sweep<0>(dt), exchange_cells(q), vof_sweep<1>(dt), exchange_cells(q), vof_sweep<2>(dt);
  else
    vof_sweep<2>(dt), exchange_cells(q), vof_sweep<1>(dt), exchange_cells(q), vof_sweep<0>(dt);
  sweep_order_ ^= 1;
  // Remove the dilatation terms (sum over the sweeps = alpha_c dt div U), new eps, alpha.
  parallel_for(nx_, ny_, nz_, [&](int i, int j, int k) {
    const std::size_t c = grid_.index(i, j, k);
    if (f_.solid[c]) return;
    // dt div U (x term rounded, y and z fused into the sum: see face_flux_difference).
    const double div_x = face_flux_difference<0>(c, i, j, k) * m_.inv_h[0][i];
    const double div_xy = std::fma(face_flux_difference<1>(c, i, j, k), m_.inv_h[1][j], div_x);
    const double div = std::fma(face_flux_difference<2>(c, i, j, k), m_.inv_h[2][k], div_xy);
    q[c] = std::fma(-acut[c], dt * div, q[c]);
    const double e_new = f_.eps[c];
    const double a = q[c] / e_new;
    const double ac = std::clamp(a, 0.0, 1.0);
    f_.clip[c] = std::abs(ac - a) * e_new;
    f_.alpha[c] = ac;
  });
  exchange_cells(f_.alpha);  // the last sweep's ghosts, as their owners have them
  // The clipped volume (a reported diagnostic).
  ExactSum clipped;
  for_owned([&](int i, int j, int k, std::size_t c) {
    if (!f_.solid[c] && f_.clip[c] != 0) clipped += f_.clip[c] * grid_.volume(i, j, k);
  });
  info_.alpha_clipped = comm_.sum(clipped);
  advect_charge_tag(dt);
  exchange_cells(f_.tag);
}

// U_+ - U_- along D of cell c = (i, j, k), U = eps_f u the superficial face velocity (the cell's
// own eps at the domain ends). The fused multiply-adds of this file are written out, in the forms
// the compiler chose before the loops were threaded, so that the rounding (and the results, to
// the last bit) does not depend on how the compiler contracts the loops.
template <int D>
double Solver::face_flux_difference(std::size_t c, int i, int j, int k) const {
  const std::size_t cst = D == 0 ? 1 : D == 1 ? std::size_t(nx_) : std::size_t(nx_) * ny_;
  const int ijk[3] = {i, j, k};
  const int id = ijk[D], n = grid_.n(D);
  const std::size_t fl = face_index(D, i, j, k), fu = fl + m_.face_stride[D];
  const double el = id > 0 ? 0.5 * (f_.eps[c] + f_.eps[c - cst]) : f_.eps[c];
  const double eu = id < n - 1 ? 0.5 * (f_.eps[c] + f_.eps[c + cst]) : f_.eps[c];
  return std::fma(eu, f_.uf[D][fu], -(el * f_.uf[D][fl]));
}

// One sweep along D: the swept water volumes through the D-faces from the current q, then q
// updated with them and the dilatation term.
template <int D>
void Solver::vof_sweep(double dt) {
  constexpr int E1 = (D + 1) % 3, E2 = (D + 2) % 3;
  const std::size_t cst = D == 0 ? 1 : D == 1 ? std::size_t(nx_) : std::size_t(nx_) * ny_;
  const int n = grid_.n(D);
  auto& q = f_.q;
  const auto& acut = f_.work;
  auto& F = f_.flux_w[D];
  const auto& u = f_.uf[D];
  const auto& open = f_.open[D];
  auto fraction = [&](std::size_t c) { return std::clamp(q[c] * f_.inv_eps_old[c], 0.0, 1.0); };
  // On the run box: the ghosts beyond take q, alpha and the tag from the exchanges after.
  const RunBox run_f = run_faces(D), run_c = run_cells();
  parallel_for_rows(m_.fn[D][0], m_.fn[D][1], m_.fn[D][2], [&](int j, int k) {
    if (!run_f.has_row(j, k)) return;
    std::size_t f = face_index(D, run_f.lo[0], j, k);
    for (int i = run_f.lo[0]; i < run_f.hi[0]; ++i, ++f) {
      F[f] = 0;
      if (!open[f] || u[f] == 0) continue;
      const int ijk[3] = {i, j, k};
      const int id = ijk[D];
      int c3[3] = {i, j, k};
      const bool pos = u[f] > 0;
      const int don = pos ? id - 1 : id;  // donor cell index along D
      const double A = m_.h[E1][ijk[E1]] * m_.h[E2][ijk[E2]];
      // Inflow through an outlet carries the adjacent cell's phase (zero gradient).
      c3[D] = std::clamp(don, 0, n - 1);
      const std::size_t c = grid_.index(c3[0], c3[1], c3[2]);
      const std::size_t other = (id == 0 || id == n) ? c : (pos ? c + cst : c - cst);
      const double U = 0.5 * (f_.eps[c] + f_.eps[other]) * u[f];
      const double a = fraction(c);
      if (don < 0 || don >= n) {  // inflow through the boundary
        F[f] = (open[f] == kFaceInlet ? par_.inlet_water_fraction : a) * U * A * dt;
        continue;
      }
      const double am = don > 0 ? fraction(c - cst) : a;
      const double ap = don < n - 1 ? fraction(c + cst) : a;
      const double cfl = std::min(1.0, std::abs(U) * dt * m_.inv_h[D][don] / f_.eps[c]);
      const double frac = pos ? swept_fraction(a, am, ap, 1 - cfl, 1, par_.thinc_beta)
                              : swept_fraction(a, am, ap, 0, cfl, par_.thinc_beta);
      F[f] = frac * U * A * dt;
    }
  });
  parallel_for_rows(nx_, ny_, nz_, [&](int j, int k) {
    if (!run_c.has_row(j, k)) return;
    const std::size_t c0 = grid_.index(0, j, k);
    for (int i = run_c.lo[0]; i < run_c.hi[0]; ++i) {
      const std::size_t c = c0 + i;
      if (f_.solid[c]) continue;
      const std::size_t fl = face_index(D, i, j, k), fu = fl + m_.face_stride[D];
      const double inv_V = m_.inv_h[0][i] * m_.inv_h[1][j] * m_.inv_h[2][k];
      const double dil = face_flux_difference<D>(c, i, j, k) * m_.inv_h[D][D == 0   ? i
                                                                           : D == 1 ? j
                                                                                    : k];
      const double swept = F[fl] - F[fu];
      q[c] += D == 0 ? std::fma(swept, inv_V, acut[c] * (dt * dil))
                     : std::fma(acut[c], dt * dil, swept * inv_V);
    }
  });
}

void Solver::advect_charge_tag(double dt) {
  // Charge-gas tag: charge volume Qc = c * gas volume, upwind gas fluxes, and the tag of the
  // cell for its own compression/expansion (gas volume change not explained by the fluxes).
  const std::size_t cst[3] = {1, std::size_t(nx_), std::size_t(nx_) * ny_};
  parallel_for(nx_, ny_, nz_, [&](int i, int j, int k) {
    const std::size_t c = grid_.index(i, j, k);
    if (f_.solid[c]) return;
    const double V = grid_.volume(i, j, k);
    const double gas_new = f_.eps[c] * (1 - f_.alpha[c]) * V;
    if (!(gas_new > 1e-9 * V)) {  // no gas to tag: keep the last tag
      f_.work[c] = f_.tag[c];
      return;
    }
    const int ijk[3] = {i, j, k};
    // Far from the charge gas (this cell and its neighbours untagged) the tag stays 0.
    bool near_charge = f_.tag[c] > 0;
    for (int d = 0; d < 3 && !near_charge; ++d) {
      if (ijk[d] > 0 && f_.tag[c - cst[d]] > 0) near_charge = true;
      if (ijk[d] < grid_.n(d) - 1 && f_.tag[c + cst[d]] > 0) near_charge = true;
    }
    if (!near_charge) {
      f_.work[c] = 0;
      return;
    }
    double net_gas_out = 0, net_charge_out = 0;
    for (int d = 0; d < 3; ++d) {
      const int id = ijk[d], n = grid_.n(d);
      const int e1 = (d + 1) % 3, e2 = (d + 2) % 3;
      const double A = m_.h[e1][ijk[e1]] * m_.h[e2][ijk[e2]];
      for (int s = 0; s < 2; ++s) {
        int f3[3] = {i, j, k};
        f3[d] += s;
        const std::size_t f = face_index(d, f3[0], f3[1], f3[2]);
        if (!f_.open[d][f]) continue;
        const int fid = id + s;
        const bool boundary = fid == 0 || fid == n;
        const std::size_t nb = boundary ? c : (s ? c + cst[d] : c - cst[d]);
        const double eps_f = boundary ? f_.eps[c] : 0.5 * (f_.eps[c] + f_.eps[nb]);
        const double G = eps_f * f_.uf[d][f] * A * dt - f_.flux_w[d][f];  // gas volume, + along d
        const double out = s ? G : -G;
        // Inflow through an inlet is free of charge gas; through an outlet, as the cell.
        const double c_up = out > 0    ? f_.tag[c]
                            : boundary ? (f_.open[d][f] == kFaceInlet ? 0.0 : f_.tag[c])
                                       : f_.tag[nb];
        net_gas_out += out, net_charge_out += c_up * out;
      }
    }
    const double compress = gas_new - f_.gas_old[c] * V + net_gas_out;
    const double Qc = f_.tag[c] * f_.gas_old[c] * V - net_charge_out + f_.tag[c] * compress;
    f_.work[c] = std::clamp(Qc / gas_new, 0.0, 1.0);
  });
  parallel_for_range(grid_.cells(), [&](std::size_t c) {
    if (!f_.solid[c]) f_.tag[c] = f_.work[c];
  });
}

}  // namespace uwb::fluid
