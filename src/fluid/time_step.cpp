// Time-step control: the step from the convective, viscous and bubble-dynamics limits, and the
// checks after a step (gas pressure change, finite fields).
#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "uwblast/core/error.hpp"
#include "uwblast/core/parallel_for.hpp"
#include "uwblast/fluid/solver.hpp"
#include "uwblast/fluid/step_limit.hpp"

namespace uwb::fluid {

double Solver::choose_dt(double dt_cap) const {
  double dt = std::min(dt_cap, par_.dt_max);
  double rate = 0;  // max |u| / h over the faces
  for (int d = 0; d < 3; ++d) {
    const int n = grid_.n(d);
    const auto& u = f_.uf[d];
    const auto& ih = m_.inv_h[d];
    rate = parallel_max(m_.fn[d][0], m_.fn[d][1], m_.fn[d][2], rate, [&](int i, int j, int k) {
      const int ijk[3] = {i, j, k};
      return std::abs(u[face_index(d, i, j, k)]) * ih[std::min(ijk[d], n - 1)];
    });
  }
  rate = comm_.max(rate);  // every rank takes the same step
  if (rate > 0) dt = std::min(dt, par_.cfl / rate);
  // Explicit viscosity: a quarter of the diffusion limit 1 / (2 nu sum 1/h^2), so that with the
  // convective Courant number (<= 0.5) the upwind-diffusion step stays stable.
  if (nu_max_ > 0) dt = std::min(dt, 0.25 / (nu_max_ * m_.inv_h2_sum));
  // A charge starts far from equilibrium: take a small first step and let the limits engage.
  if (dt_prev_ == 0 && !par_.gas_regions.empty()) dt = std::min(dt, 0.1 * par_.dt_max);
  if (dt_prev_ == 0) dt = std::min(dt, first_step_limit(par_));   // even with a long dt_max
  if (fire_step_limit_ > 0) dt = std::min(dt, fire_step_limit_);  // a delayed region just fired
  // Land on the next delayed region's start (it fires at a step's start).
  if (const double rest = next_region_time() - time_; rest > 0) dt = std::min(dt, rest);
  if (dt_prev_ > 0) {
    dt = std::min(dt, 1.5 * dt_prev_);
    if (last_gas_change_ > par_.max_gas_pressure_change)
      dt = std::min(dt, dt_prev_ * par_.max_gas_pressure_change / last_gas_change_);
  }
  return dt;
}

void Solver::check_dt(double dt) const {
  if (!(dt >= par_.dt_min))
    throw Error(
        fmt::format("fluid: time step {:.3g} s fell below dt_min {:.3g} s at t = {:.6g} s "
                    "(max speed {:.3g} m/s): the flow is blowing up",
                    dt, par_.dt_min, time_, info_.max_speed));
}

// The bubble-dynamics limit of the next step (relative pressure change of the gas in this one),
// the largest speed, and a stop on non-finite fields.
void Solver::finish_step_checks() {
  const auto &p = f_.p, &p_old = f_.p_old, &alpha = f_.alpha;
  // A field that is not finite somewhere (on any rank) stops the run.
  const bool finite = !comm_.any(parallel_max(nx_, ny_, nz_, 0.0, [&](int i, int j, int k) {
                                   const std::size_t c = grid_.index(i, j, k);
                                   return std::isfinite(p[c] + alpha[c]) ? 0.0 : 1.0;
                                 }) > 0);
  last_gas_change_ = parallel_max(nx_, ny_, nz_, 0.0, [&](int i, int j, int k) {
    const std::size_t c = grid_.index(i, j, k);
    return alpha[c] < 0.5 && !f_.solid[c]
               ? std::abs(p[c] - p_old[c]) / std::max(p_old[c], kPressureFloor)
               : 0.0;
  });
  double vmax = 0;
  for (int d = 0; d < 3; ++d)
    vmax = parallel_max(m_.fn[d][0], m_.fn[d][1], m_.fn[d][2], vmax, [&](int i, int j, int k) {
      return std::abs(f_.uf[d][face_index(d, i, j, k)]);
    });
  last_gas_change_ = comm_.max(last_gas_change_);
  vmax = comm_.max(vmax);
  info_.max_speed = vmax;
  if (std::isfinite(vmax) && finite) return;
  std::size_t bad = 0;
  while (bad < p.size() && std::isfinite(p[bad]) && std::isfinite(alpha[bad])) ++bad;
  const std::size_t c = std::min(bad, p.size() - 1);
  throw Error(fmt::format(
      "fluid: non-finite velocity, pressure or water fraction at t = {:.6g} s "
      "(step {}): first bad cell of rank {} ({}, {}, {}) p = {} alpha = {}, max |u| = {}",
      time_, steps_, comm_.rank(), c % nx_ + stored_.lo[0], c / nx_ % ny_ + stored_.lo[1],
      c / (std::size_t(nx_) * ny_) + stored_.lo[2], p[c], alpha[c], vmax));
}

}  // namespace uwb::fluid
