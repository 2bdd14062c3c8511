// The charge at t = 0: its gas as the solver filled it (region, pores, the water column's
// pressure on it) and its state, set once the pores are known. The sums run on one thread in
// cell order: they set the charge's state (a physics input).
#include <fmt/format.h>

#include <cmath>
#include <utility>

#include "uwblast/core/error.hpp"
#include "uwblast/fluid/solver.hpp"

namespace uwb::fluid {

// The share g of a cell that the gas regions' sub-samples fill is c (1 - alpha) at t = 0
// (fill_water_and_gas: alpha = w (1 - g), c = g / (1 - alpha)).
ChargeFill Solver::charge_fill() const {
  if (steps_ > 0) throw Error("fluid: the charge's fill is known at t = 0 only");
  ChargeFill r;
  long long cells = 0;
  ExactSum region, pores;
  for_owned([&](int i, int j, int k, std::size_t c) {
    if (f_.solid[c] || f_.tag[c] <= 0) return;
    const double g = f_.tag[c] * (1 - f_.alpha[c]);
    region += g * grid_.volume(i, j, k);
    pores += g * f_.eps[c] * grid_.volume(i, j, k);
    ++cells;
  });
  const std::vector<double> t = comm_.sum({region, pores});
  r.region_volume = t[0], r.pore_volume = t[1];
  r.cells = std::size_t(comm_.sum(cells));
  r.ambient_pressure = p_charge_ambient_;
  return r;
}

double Solver::start_charge(double density, double pressure) {
  if (steps_ > 0 || par_.gas_regions.empty())
    throw Error("fluid: the charge's state is set before the first step, with a gas region");
  if (!(density > 0) || !std::isfinite(pressure))
    throw Error(fmt::format("fluid: charge gas density {} kg/m^3 must be > 0, pressure {} finite",
                            density, pressure));
  // At the column's pressure: the column holds the charge gas, whose density at that pressure
  // is `density`; two more passes settle that (the gas weighs ~1e-5 of the column).
  const bool ambient = pressure <= 0;
  double p = ambient ? p_charge_ambient_ : pressure;
  for (int pass = 0; pass < (ambient ? 3 : 1); ++pass) {
    if (pass > 0) p = p_charge_ambient_;
    for (auto& r : par_.gas_regions)
      r.pressure = p, r.temperature = p / (density * par_.charge.R_gas);
    p_charge0_ = p, rho_charge0_ = density;
    initialise_pressure();
  }
  return p;
}

void Solver::set_charge_burn(ChargeBurn burn) {
  if (steps_ > 0) throw Error("fluid: the charge's burn is set before the first step");
  par_.charge_burn = std::move(burn);
}

}  // namespace uwb::fluid
