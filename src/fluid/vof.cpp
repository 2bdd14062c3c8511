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
  const std::size_t nc = grid_.cells();
  const std::size_t cst[3] = {1, std::size_t(nx_), std::size_t(nx_) * ny_};
  if (gas_old_.size() != nc) gas_old_.assign(nc, 0.0);
  auto& q = q_;
  auto& acut = work_;  // alpha_c of W&Y, fixed during the sweeps
  for (std::size_t c = 0; c < nc; ++c) {
    q[c] = eps_old_[c] * alpha_[c];  // eps_ already holds eps^{n+1} (step())
    acut[c] = alpha_[c] >= 0.5 ? 1.0 : 0.0;
    gas_old_[c] = eps_old_[c] * (1 - alpha_[c]);
  }
  // Sweep order alternates between x, y, z and z, y, x (Strang-like symmetry over two steps).
  const int order[2][3] = {{0, 1, 2}, {2, 1, 0}};
  const int* ord = order[sweep_order_];
  sweep_order_ ^= 1;
  for (int sw = 0; sw < 3; ++sw) {
    const int d = ord[sw];
    const int n = grid_.n(d);
    auto& F = flux_w_[d];
    // Fluxes through every d-face from the current q.
    for (int k = 0; k < fn_[d][2]; ++k)
      for (int j = 0; j < fn_[d][1]; ++j)
        for (int i = 0; i < fn_[d][0]; ++i) {
          const std::size_t f = face_index(d, i, j, k);
          F[f] = 0;
          if (!open_[d][f] || uf_[d][f] == 0) continue;
          const int ijk[3] = {i, j, k};
          const int id = ijk[d];
          int c3[3] = {i, j, k};
          const bool pos = uf_[d][f] > 0;
          const int don = pos ? id - 1 : id;  // donor cell index along d
          const double A =
              grid_.volume(std::min(i, nx_ - 1), std::min(j, ny_ - 1), std::min(k, nz_ - 1)) /
              h_[d][std::min(id, n - 1)];
          // Inflow through an outlet carries the adjacent cell's phase (zero gradient).
          c3[d] = std::clamp(don, 0, n - 1);
          const std::size_t c = grid_.index(c3[0], c3[1], c3[2]);
          const std::size_t other = (id == 0 || id == n) ? c : (pos ? c + cst[d] : c - cst[d]);
          const double eps_f = 0.5 * (eps_[c] + eps_[other]);
          const double U = eps_f * uf_[d][f];
          const double a = std::clamp(q[c] / eps_old_[c], 0.0, 1.0);
          if (don < 0 || don >= n) {
            F[f] = a * U * A * dt;
            continue;
          }
          const double am =
              don > 0 ? std::clamp(q[c - cst[d]] / eps_old_[c - cst[d]], 0.0, 1.0) : a;
          const double ap =
              don < n - 1 ? std::clamp(q[c + cst[d]] / eps_old_[c + cst[d]], 0.0, 1.0) : a;
          const double cfl = std::min(1.0, std::abs(U) * dt / (eps_[c] * h_[d][don]));
          const double frac = pos ? swept_fraction(a, am, ap, 1 - cfl, 1, par_.thinc_beta)
                                  : swept_fraction(a, am, ap, 0, cfl, par_.thinc_beta);
          F[f] = frac * U * A * dt;
        }
    // Update q with the fluxes and the dilatation term.
    for (int k = 0; k < nz_; ++k)
      for (int j = 0; j < ny_; ++j)
        for (int i = 0; i < nx_; ++i) {
          const std::size_t c = grid_.index(i, j, k);
          if (solid_[c]) continue;
          int lo[3] = {i, j, k};
          const std::size_t fl = face_index(d, lo[0], lo[1], lo[2]);
          lo[d] += 1;
          const std::size_t fu = face_index(d, lo[0], lo[1], lo[2]);
          const double V = grid_.volume(i, j, k), A = V / h_[d][lo[d] - 1];
          const int id = lo[d] - 1;
          const double el = id > 0 ? 0.5 * (eps_[c] + eps_[c - cst[d]]) : eps_[c];
          const double eu = id < n - 1 ? 0.5 * (eps_[c] + eps_[c + cst[d]]) : eps_[c];
          const double dil = dt * A * (eu * uf_[d][fu] - el * uf_[d][fl]) / V;
          q[c] += -(F[fu] - F[fl]) / V + acut[c] * dil;
        }
  }
  // Remove the dilatation terms (sum over the sweeps = alpha_c dt div U), new eps, alpha.
  double clipped = 0;
  for (int k = 0; k < nz_; ++k)
    for (int j = 0; j < ny_; ++j)
      for (int i = 0; i < nx_; ++i) {
        const std::size_t c = grid_.index(i, j, k);
        if (solid_[c]) continue;
        const double V = grid_.volume(i, j, k);
        const int ijk[3] = {i, j, k};
        double divU = 0;
        for (int d = 0; d < 3; ++d) {
          int lo[3] = {i, j, k};
          const std::size_t fl = face_index(d, lo[0], lo[1], lo[2]);
          lo[d] += 1;
          const std::size_t fu = face_index(d, lo[0], lo[1], lo[2]);
          const int id = ijk[d], n = grid_.n(d);
          const double el = id > 0 ? 0.5 * (eps_[c] + eps_[c - cst[d]]) : eps_[c];
          const double eu = id < n - 1 ? 0.5 * (eps_[c] + eps_[c + cst[d]]) : eps_[c];
          divU += (eu * uf_[d][fu] - el * uf_[d][fl]) / h_[d][id];
        }
        q[c] -= acut[c] * dt * divU;
        const double e_new = eps_[c];
        double a = q[c] / e_new;
        const double ac = std::clamp(a, 0.0, 1.0);
        clipped += std::abs(ac - a) * e_new * V;
        alpha_[c] = ac;
      }
  info_.alpha_clipped = clipped;
  // Charge-gas tag: charge volume Qc = c * gas volume, upwind gas fluxes, and the tag of the
  // cell for its own compression/expansion (gas volume change not explained by the fluxes).
  for (std::size_t c = 0; c < nc; ++c) q[c] = tag_[c] * gas_old_[c];  // per cell volume
  for (int k = 0; k < nz_; ++k)
    for (int j = 0; j < ny_; ++j)
      for (int i = 0; i < nx_; ++i) {
        const std::size_t c = grid_.index(i, j, k);
        if (solid_[c]) continue;
        const double V = grid_.volume(i, j, k);
        const int ijk[3] = {i, j, k};
        double net_gas_out = 0, net_charge_out = 0;
        for (int d = 0; d < 3; ++d) {
          const int id = ijk[d], n = grid_.n(d);
          for (int s = 0; s < 2; ++s) {
            int f3[3] = {i, j, k};
            f3[d] += s;
            const std::size_t f = face_index(d, f3[0], f3[1], f3[2]);
            if (!open_[d][f]) continue;
            const int fid = id + s;
            const bool boundary = fid == 0 || fid == n;
            const std::size_t nb = boundary ? c : (s ? c + cst[d] : c - cst[d]);
            const double A = V / h_[d][id];
            const double eps_f = boundary ? eps_[c] : 0.5 * (eps_[c] + eps_[nb]);
            const double G = eps_f * uf_[d][f] * A * dt - flux_w_[d][f];  // gas volume, + along d
            const double out = s ? G : -G;
            const double c_up = out > 0 || boundary ? tag_[c] : tag_[nb];
            net_gas_out += out, net_charge_out += c_up * out;
          }
        }
        const double gas_new = eps_[c] * (1 - alpha_[c]) * V;
        const double compress = gas_new - gas_old_[c] * V + net_gas_out;
        const double Qc = q[c] * V - net_charge_out + tag_[c] * compress;
        work_[c] = gas_new > 1e-9 * V ? std::clamp(Qc / gas_new, 0.0, 1.0) : tag_[c];
      }
  for (std::size_t c = 0; c < nc; ++c)
    if (!solid_[c]) tag_[c] = work_[c];
}

}  // namespace uwb::fluid
