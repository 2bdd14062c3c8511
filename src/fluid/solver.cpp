// Solver set-up and the sequence of a step; the cell-centred velocity.
#include "uwblast/fluid/solver.hpp"

#include <algorithm>
#include <chrono>

#include "halos.hpp"
#include "uwblast/core/parallel_for.hpp"

namespace uwb::fluid {

Solver::Solver(Grid grid, FluidParams params, par::Comm comm, int ghost_layers)
    : comm_(comm),
      ghost_(std::max(ghost_layers, int(kGhost))),
      global_(std::move(grid)),
      decomp_(decompose(comm_, global_, params)),
      stored_(owned_box().grown(ghost_, decomp_.global())),
      grid_(comm_.size() == 1 ? global_ : local_grid(global_, stored_)),
      par_(std::move(params)),
      nx_(grid_.nx()),
      ny_(grid_.ny()),
      nz_(grid_.nz()),
      m_(grid_),
      f_(grid_.cells(), m_) {
  check_params();
  make_halos();
  // The viscous step limit is the whole grid's.
  if (comm_.size() > 1) m_.inv_h2_sum = GridMetrics(global_).inv_h2_sum;
  psolve_ = std::make_unique<PressureSolver>(comm_, owned_box(), par_.pressure_solver);
  initialise();
}

double Solver::step(double dt_cap) {
  fire_due_regions();
  const double dt = choose_dt(dt_cap);
  check_dt(dt);
  info_ = StepInfo{};
  info_.dt = dt;
  halo_wall_ = 0;
  // eps^{n+1} first, so that the projected velocity carries the volume the particles displace
  // and the interface is advected with that divergence (water volume exact).
  if (halos_) {  // the coupling wrote its inputs on the owned cells at least
    exchange_cells(f_.eps), exchange_cells(f_.deps_dt), exchange_cells(f_.K);
    const auto t0 = std::chrono::steady_clock::now();
    halos_->cells.exchange(f_.S);  // a Vec3 a cell
    halo_wall_ += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  }
  f_.eps_old = f_.eps;
  parallel_for_range(grid_.cells(), [&](std::size_t c) {
    f_.eps[c] = std::clamp(f_.eps[c] + dt * f_.deps_dt[c], par_.eps_min, 1.0);
  });
  burn(dt);
  const bool heated = heat_step_ != 0 || contact_heat_step_ != 0 || mass_step_ > 0;
  const double mass_before = heated ? charge_gas_mass() : 0.0;
  using clk = std::chrono::steady_clock;
  const auto t0 = clk::now();
  predict_momentum(dt);
  const auto t1 = clk::now();
  project(dt);
  const auto t2 = clk::now();
  advect_vof(dt);
  const auto t3 = clk::now();
  update_properties();
  if (heated) conserve_charge_mass(mass_before + mass_step_);
  finish_step_checks();
  const auto t4 = clk::now();
  info_.wall_momentum = std::chrono::duration<double>(t1 - t0).count();
  info_.wall_pressure = std::chrono::duration<double>(t2 - t1).count();
  info_.wall_vof = std::chrono::duration<double>(t3 - t2).count();
  info_.wall_other = std::chrono::duration<double>(t4 - t3).count();
  info_.wall_halo = halo_wall_;
  dt_prev_ = dt;
  time_ += dt;
  ++steps_;
  return dt;
}

Vec3 Solver::velocity(std::size_t c) const {
  const int i = int(c % nx_), j = int(c / nx_ % ny_), k = int(c / (std::size_t(nx_) * ny_));
  const auto& u = f_.uf;
  return {0.5 * (u[0][face_index(0, i, j, k)] + u[0][face_index(0, i + 1, j, k)]),
          0.5 * (u[1][face_index(1, i, j, k)] + u[1][face_index(1, i, j + 1, k)]),
          0.5 * (u[2][face_index(2, i, j, k)] + u[2][face_index(2, i, j, k + 1)])};
}

std::vector<Vec3> Solver::velocity() const {
  std::vector<Vec3> v(grid_.cells());
  parallel_for_range(v.size(), [&](std::size_t c) { v[c] = velocity(c); });
  return v;
}

}  // namespace uwb::fluid
