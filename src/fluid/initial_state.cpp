// The state at t = 0: solid cells, water (below the level and in the boxes), the charge-gas
// regions, the gases' adiabats and the pressure (hydrostatic or uniform, the charge's inside).
#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "region_share.hpp"
#include "uwblast/core/error.hpp"
#include "uwblast/core/parallel_for.hpp"
#include "uwblast/fluid/solver.hpp"

namespace uwb::fluid {

namespace {

// Volume fraction of cell [a, b] (per axis) inside box.
double box_overlap(const Box& bx, const Vec3& a, const Vec3& b) {
  double f = 1;
  for (int d = 0; d < 3; ++d) {
    const double lo = std::max(a[d], bx.lo[d]), hi = std::min(b[d], bx.hi[d]);
    f *= std::max(0.0, hi - lo) / (b[d] - a[d]);
  }
  return f;
}

}  // namespace

void Solver::check_params() const {
  if (!(par_.rho_water > 0) || !(par_.air.gamma > 1) || !(par_.charge.gamma > 1))
    throw Error("fluid: water density must be > 0 and gas gamma > 1");
  const bool inlet =
      std::count(par_.boundary.begin(), par_.boundary.end(), Boundary::VelocityInlet);
  const bool outlet =
      std::count(par_.boundary.begin(), par_.boundary.end(), Boundary::PressureOutlet);
  if (inlet && !outlet)
    throw Error(
        "fluid: a velocity inlet needs a pressure outlet (the inflow must leave, and the "
        "outlet fixes the pressure)");
  if (!(par_.inlet_water_fraction >= 0 && par_.inlet_water_fraction <= 1))
    throw Error("fluid: the inlet water fraction must lie in [0, 1]");
  if (!(par_.pressure_strain_tol > 0)) throw Error("fluid: the pressure tolerance must be > 0");
  double t_prev = 0;
  for (const auto& r : par_.gas_regions) {
    if (!(r.start_time >= t_prev) || !std::isfinite(r.start_time))
      throw Error(fmt::format(
          "fluid: gas region start times must be finite, >= 0 and in firing order (a region "
          "starting at {} s follows one at {} s)",
          r.start_time, t_prev));
    t_prev = r.start_time;
  }
}

void Solver::initialise() {
  mark_solids();
  classify_faces();
  ExactSum v2;  // the norm scales the pressure tolerance
  for_owned([&](int i, int j, int k, std::size_t c) {
    if (!f_.solid[c]) v2 += std::pow(grid_.volume(i, j, k), 2);
  });
  volume_norm_ = std::sqrt(comm_.sum(v2));
  fill_water_and_gas();
  regions_fired_ = std::count_if(par_.gas_regions.begin(), par_.gas_regions.end(),
                                 [](const GasRegion& r) { return r.start_time <= 0; });
  for (auto* v : {&region_heat_step_, &region_mass_step_, &region_mass_added_})
    v->assign(par_.gas_regions.size(), 0.0);
  set_gas_references();
  initialise_pressure();
}

// Solid: the cells whose centre lies inside an obstacle.
void Solver::mark_solids() {
  parallel_for(nx_, ny_, nz_, [&](int i, int j, int k) {
    const Vec3 c = grid_.center(i, j, k);
    for (const auto& o : par_.obstacles)
      if (c.x > o.lo.x && c.x < o.hi.x && c.y > o.lo.y && c.y < o.hi.y && c.z > o.lo.z &&
          c.z < o.hi.z)
        f_.solid[grid_.index(i, j, k)] = 1;
  });
}

// Water below the level and in the boxes (exact overlap of axis-aligned boxes); the charge gas
// of the gas regions by subsampling.
void Solver::fill_water_and_gas() {
  Box level{grid_.lo() - Vec3{1, 1, 1}, grid_.hi() + Vec3{1, 1, 1}};
  level.hi.z = par_.water_level;
  parallel_for(nx_, ny_, nz_, [&](int i, int j, int k) {
    const std::size_t c = grid_.index(i, j, k);
    const Vec3 a{grid_.node(0, i), grid_.node(1, j), grid_.node(2, k)};
    const Vec3 b{grid_.node(0, i + 1), grid_.node(1, j + 1), grid_.node(2, k + 1)};
    double w = box_overlap(level, a, b);
    for (const auto& bx : par_.water_boxes) w = std::max(w, box_overlap(bx, a, b));
    // The charge gas fraction of the cell: the regions filled at t = 0 (the others fire later).
    const double g = sampled_share(a, b, [&](const Vec3& x) {
      for (const auto& r : par_.gas_regions)
        if (r.start_time <= 0 && inside(r, x)) return true;
      return false;
    });
    auto& alpha = f_.alpha;
    alpha[c] = f_.solid[c] ? 0.0 : w * (1 - g);
    f_.tag[c] = (1 - alpha[c]) > 0 ? std::min(1.0, g / std::max(1e-300, 1 - alpha[c])) : 0.0;
  });
}

// Gas states: the ambient air at the outlet pressure and T_air; the charge at its region's p, T.
void Solver::set_gas_references() {
  const double p_top = outlet_pressure();
  p_air0_ = p_top, rho_air0_ = p_top / (par_.air.R_gas * par_.T_air);
  if (!par_.gas_regions.empty()) {
    const auto& r = par_.gas_regions.front();
    p_charge0_ = r.pressure, rho_charge0_ = r.pressure / (par_.charge.R_gas * r.temperature);
  } else {
    p_charge0_ = p_air0_, rho_charge0_ = rho_air0_;
  }
}

// Pressure: hydrostatic column by column from the top (the discrete balance of the projection,
// face density = mean of its cells), or uniform; then the charge pressure.
void Solver::initialise_pressure() {
  const double p_top = outlet_pressure();
  auto& p = f_.p;
  const auto& rho = f_.rho;
  std::fill(p.begin(), p.end(), p_top);
  update_properties();
  if (par_.hydrostatic_init) {
    const double g = -par_.gravity.z;
    // Below another rank's cells a column starts from its top ghost, which the exchange fills;
    // a column crosses at most one box per rank, so that many passes make it the serial one.
    for (int it = 0; it < 3; ++it) {  // the gas density depends on p: iterate
      for (int pass = 0; pass < comm_.size(); ++pass) {
        for (int j = 0; j < ny_; ++j)
          for (int i = 0; i < nx_; ++i) {
            std::size_t c = grid_.index(i, j, nz_ - 1);
            if (at_hi_[2]) p[c] = p_top + rho[c] * g * 0.5 * m_.h[2][nz_ - 1];
            for (int k = nz_ - 2; k >= 0; --k) {
              const std::size_t cl = grid_.index(i, j, k), cu = grid_.index(i, j, k + 1);
              p[cl] = p[cu] + 0.5 * (rho[cl] + rho[cu]) * g * m_.dc[2][k + 1];
            }
          }
        exchange_cells(p);
      }
      update_properties();
    }
  }
  p_charge_ambient_ = charge_mean_pressure();  // the water column's, before the charge's
  // Every cell holding charge gas starts at the charge pressure (its water too): a mixed cell
  // at the ambient pressure would hold low-pressure charge gas, which the first steps would
  // compress irreversibly and the bubble would lose energy.
  parallel_for_range(grid_.cells(), [&](std::size_t c) {
    if (f_.tag[c] > 0 && f_.alpha[c] < 1) p[c] = p_charge0_;
  });
  update_properties();
}

}  // namespace uwb::fluid
