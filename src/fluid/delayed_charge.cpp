// Delayed gas regions: the holes of a multi-hole shot that fire later. At the first step that
// starts at a region's start time (the steps land on it), its share g of each cell replaces
// that much of the cell's water by charge gas at the region's pressure, as the fill at t = 0
// does; the gas's density is the charge adiabat's at that pressure (docs/theory.md, "Delayed
// holes").
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "region_share.hpp"
#include "uwblast/core/error.hpp"
#include "uwblast/core/parallel_for.hpp"
#include "uwblast/fluid/solver.hpp"
#include "uwblast/fluid/step_limit.hpp"

namespace uwb::fluid {

namespace {
// A region fires at a step start within this of its start time (below the smallest step).
double fire_tolerance(const FluidParams& p) {
  return std::max(1e-12, p.dt_min);
}

bool cell_meets_box(const Vec3& a, const Vec3& b, const Box& bx) {
  for (int d = 0; d < 3; ++d)
    if (b[d] < bx.lo[d] || a[d] > bx.hi[d]) return false;
  return true;
}

Box bounds(const GasRegion& r) {
  const Vec3 h = r.shape == GasRegion::Shape::Box        ? 0.5 * r.size
                 : r.shape == GasRegion::Shape::Cylinder ? Vec3{r.radius, r.radius, 0.5 * r.height}
                                                         : Vec3{r.radius, r.radius, r.radius};
  return {r.center - h, r.center + h};
}
}  // namespace

double Solver::next_region_time() const {
  const auto& rs = par_.gas_regions;
  return std::size_t(regions_fired_) < rs.size() ? rs[regions_fired_].start_time
                                                 : std::numeric_limits<double>::infinity();
}

ChargeFill Solver::region_fill(std::size_t r) const {
  if (r >= par_.gas_regions.size())
    throw Error(fmt::format("fluid: no gas region {} ({} regions)", r, par_.gas_regions.size()));
  const GasRegion& reg = par_.gas_regions[r];
  const Box bx = bounds(reg);
  ChargeFill f;
  ExactSum region, pores, p_weighted;
  long long cells = 0;
  for_owned([&](int i, int j, int k, std::size_t c) {
    const Vec3 a{grid_.node(0, i), grid_.node(1, j), grid_.node(2, k)};
    const Vec3 b{grid_.node(0, i + 1), grid_.node(1, j + 1), grid_.node(2, k + 1)};
    if (f_.solid[c] || !cell_meets_box(a, b, bx)) return;
    const double g = sampled_share(a, b, [&](const Vec3& x) { return inside(reg, x); });
    if (g <= 0) return;
    const double v = g * grid_.volume(i, j, k);
    region += v, pores += v * f_.eps[c], p_weighted += v * f_.eps[c] * f_.p[c];
    ++cells;
  });
  const std::vector<double> t = comm_.sum({region, pores, p_weighted});
  f.region_volume = t[0], f.pore_volume = t[1];
  f.cells = std::size_t(comm_.sum(cells));
  f.ambient_pressure = f.pore_volume > 0 ? t[2] / f.pore_volume : 0.0;
  return f;
}

void Solver::set_region_pressure(std::size_t r, double pressure) {
  if (r >= par_.gas_regions.size() || r < std::size_t(regions_fired_))
    throw Error(fmt::format(
        "fluid: gas region {} has filled already (or does not exist): its pressure is set "
        "before it fires",
        r));
  if (!(pressure > kPressureFloor) || !std::isfinite(pressure))
    throw Error(fmt::format("fluid: gas region {}'s pressure {} Pa must be finite and > {} Pa", r,
                            pressure, kPressureFloor));
  auto& reg = par_.gas_regions[r];
  reg.pressure = pressure;
  // On the charge's adiabat: T = p / (rho R) with rho = rho_0 (p / p_0)^(1/gamma).
  reg.temperature =
      pressure /
      (rho_charge0_ * std::pow(pressure / p_charge0_, 1.0 / par_.charge.gamma) * par_.charge.R_gas);
}

void Solver::fire_region(const GasRegion& r) {
  const Box bx = bounds(r);
  auto &alpha = f_.alpha, &tag = f_.tag, &p = f_.p;
  parallel_for(nx_, ny_, nz_, [&](int i, int j, int k) {
    if (i < own_lo_[0] || i >= own_hi_[0] || j < own_lo_[1] || j >= own_hi_[1] || k < own_lo_[2] ||
        k >= own_hi_[2])
      return;
    const std::size_t c = grid_.index(i, j, k);
    const Vec3 a{grid_.node(0, i), grid_.node(1, j), grid_.node(2, k)};
    const Vec3 b{grid_.node(0, i + 1), grid_.node(1, j + 1), grid_.node(2, k + 1)};
    if (f_.solid[c] || !cell_meets_box(a, b, bx)) return;
    const double g = sampled_share(a, b, [&](const Vec3& x) { return inside(r, x); });
    if (g <= 0) return;
    // The region's share of the water becomes charge gas; the gas there joins it, at the
    // region's pressure (as at t = 0: no low-pressure charge gas to compress irreversibly).
    const double a_old = alpha[c], charge_old = (1 - a_old) * tag[c];
    alpha[c] = a_old * (1 - g);
    tag[c] = std::min(1.0, (charge_old + a_old * g) / std::max(1e-300, 1 - alpha[c]));
    p[c] = std::max(p[c], r.pressure);
  });
  exchange_cells(alpha), exchange_cells(tag), exchange_cells(p);
}

// At a step's start: the regions due fill; the step after is limited as a first step is.
void Solver::fire_due_regions() {
  fire_step_limit_ = 0;
  const auto& rs = par_.gas_regions;
  while (std::size_t(regions_fired_) < rs.size() &&
         rs[regions_fired_].start_time - time_ <= fire_tolerance(par_)) {
    const GasRegion& r = rs[regions_fired_++];
    fire_region(r);
    const double limit = std::min(0.1 * par_.dt_max, bubble_time(r, par_) / kStepsPerBubbleTime);
    fire_step_limit_ = fire_step_limit_ > 0 ? std::min(fire_step_limit_, limit) : limit;
  }
  if (fire_step_limit_ > 0) update_properties();
}

}  // namespace uwb::fluid
