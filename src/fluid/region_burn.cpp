// A burn for each gas region (ChargeBurn::per_region): the holes of a delayed row each burn
// their own charge. The solver has one charge gas (one tag, one adiabat), so a region's part of
// it is the charge gas in the cells nearest its centre: a hole that fires late burns at its own
// bubble's pressure and heats that bubble, not the older ones beside it (docs/theory.md,
// "Delayed holes").
#include <fmt/format.h>

#include <cmath>

#include "uwblast/core/error.hpp"
#include "uwblast/fluid/solver.hpp"

namespace uwb::fluid {

// Ties go to the earlier region, so that the choice does not depend on the rank.
std::size_t Solver::charge_region_of(int i, int j, int k) const {
  const Vec3 x = grid_.center(i, j, k);
  std::size_t best = 0;
  double d_best = norm2(x - par_.gas_regions[0].center);
  for (std::size_t r = 1; r < std::size_t(regions_fired_); ++r) {
    const double d = norm2(x - par_.gas_regions[r].center);
    if (d < d_best) best = r, d_best = d;
  }
  return best;
}

// Exact sums (the burn's pressure is a physics input).
std::vector<RegionBurnInput> Solver::region_burn_inputs() const {
  const std::size_t n = std::size_t(regions_fired_);
  std::vector<ExactSum> partial(2 * n);  // sum v p, sum v for each region
  for_owned([&](int i, int j, int k, std::size_t c) {
    if (f_.solid[c] || f_.tag[c] <= 0) return;
    const double v = f_.tag[c] * (1 - f_.alpha[c]) * f_.eps[c] * grid_.volume(i, j, k);
    const std::size_t r = charge_region_of(i, j, k);
    partial[2 * r] += v * f_.p[c], partial[2 * r + 1] += v;
  });
  const std::vector<double> sums = comm_.sum(partial);
  std::vector<RegionBurnInput> in(n);
  for (std::size_t r = 0; r < n; ++r) {
    in[r].pressure = sums[2 * r + 1] > 0 ? sums[2 * r] / sums[2 * r + 1] : 0.0;
    in[r].mass_added = region_mass_added_[r];
  }
  return in;
}

void Solver::take_region_burn(const BurnStep& b) {
  const std::size_t n = std::size_t(regions_fired_);
  if (b.heat != 0 || b.mass != 0 || b.contact_heat != 0 || b.region_heat.size() != n ||
      b.region_mass.size() != n)
    throw Error(fmt::format(
        "fluid: a burn for each gas region gives one heat and one gas mass for each of the {} "
        "regions fired (it gave {} and {}) and no total or heat at the solids (it gave {} J, {} "
        "kg, {} J) at t = {} s",
        n, b.region_heat.size(), b.region_mass.size(), b.heat, b.mass, b.contact_heat, time_));
  for (std::size_t r = 0; r < n; ++r) {
    if (!(b.region_mass[r] >= 0 && std::isfinite(b.region_heat[r]) &&
          std::isfinite(b.region_mass[r])))
      throw Error(
          fmt::format("fluid: gas region {}'s burn gave heat {} J and gas mass {} kg at "
                      "t = {} s",
                      r, b.region_heat[r], b.region_mass[r], time_));
    region_heat_step_[r] = b.region_heat[r], region_mass_step_[r] = b.region_mass[r];
    heat_step_ += b.region_heat[r], mass_step_ += b.region_mass[r];
  }
}

// W per m^3 of each fired region's charge gas (0 where it holds none: the heat of a burn there is
// lost, as the whole burn's is without charge gas).
std::vector<double> Solver::region_heat_density(double dt) const {
  const std::size_t n = std::size_t(regions_fired_);
  std::vector<ExactSum> partial(n);
  for_owned([&](int i, int j, int k, std::size_t c) {
    if (f_.solid[c] || f_.tag[c] <= 0) return;
    partial[charge_region_of(i, j, k)] +=
        f_.tag[c] * (1 - f_.alpha[c]) * f_.eps[c] * grid_.volume(i, j, k);
  });
  std::vector<double> gas = comm_.sum(partial);
  for (std::size_t r = 0; r < n; ++r)
    gas[r] = gas[r] > 0 ? region_heat_step_[r] / (gas[r] * dt) : 0.0;
  return gas;
}

}  // namespace uwb::fluid
