// The gases and the charge: mixture properties from the adiabats of the air and the charge
// gas, the charge's burn (heat and gas made per step) and the charge-gas mass.
#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "uwblast/core/error.hpp"
#include "uwblast/core/parallel_for.hpp"
#include "uwblast/fluid/solver.hpp"

namespace uwb::fluid {

double Solver::gas_density(std::size_t c) const {
  const double p = std::max(f_.p[c], kPressureFloor);
  const double tc = f_.tag[c];
  // The fused multiply-adds are written out so that the rounding does not depend on how the
  // compiler contracts the callers' loops.
  double r = 0;
  if (tc > 0) r = std::fma(tc * rho_charge0_, std::pow(p / p_charge0_, 1.0 / par_.charge.gamma), r);
  if (tc < 1) r = std::fma((1 - tc) * rho_air0_, std::pow(p / p_air0_, 1.0 / par_.air.gamma), r);
  return r;
}

void Solver::update_properties() {
  const double rw = par_.rho_water, mw = par_.mu_water, mg = par_.mu_gas;
  const double ig_c = 1.0 / par_.charge.gamma, ig_a = 1.0 / par_.air.gamma;
  auto &rho = f_.rho, &mu = f_.mu, &kappa = f_.kappa;
  parallel_for_range(grid_.cells(), [&](std::size_t c) {
    const double a = f_.alpha[c];
    if (a >= 1.0) {
      rho[c] = rw, mu[c] = mw, kappa[c] = 0;
      return;
    }
    const double ag = 1 - a, tc = f_.tag[c];
    rho[c] = std::fma(ag, gas_density(c), a * rw);
    mu[c] = std::fma(a, mw, ag * mg);
    kappa[c] = ag * std::fma(tc, ig_c, (1 - tc) * ig_a) / std::max(f_.p[c], kPressureFloor);
  });
  const double nu_max = parallel_max(nx_, ny_, nz_, 0.0, [&](int i, int j, int k) {
    const std::size_t c = grid_.index(i, j, k);
    return f_.alpha[c] < 1.0 && !f_.solid[c] ? mu[c] / rho[c] : 0.0;
  });
  nu_max_ = std::max(comm_.max(nu_max), mw / rw);
}

ChargeBurn constant_heat(double energy, double duration) {
  return {[energy, duration](const BurnInput& in) {
            const double left = std::min(in.time + in.dt, duration) - in.time;
            BurnStep s;
            s.heat = duration > 0 ? energy * std::max(0.0, left) / duration : 0.0;
            return s;
          },
          false};
}

// The charge's burn over [t, t + dt], from the state at t.
void Solver::burn(double dt) {
  heat_step_ = mass_step_ = contact_heat_step_ = 0;
  std::fill(region_heat_step_.begin(), region_heat_step_.end(), 0.0);
  std::fill(region_mass_step_.begin(), region_mass_step_.end(), 0.0);
  if (!par_.charge_burn) return;
  BurnInput in;
  in.time = time_, in.dt = dt, in.pressure = charge_mean_pressure();
  in.heat_released = heat_released_, in.mass_added = mass_added_;
  if (par_.charge_burn.needs_contact) {
    in.gas_volume = charge_gas_volume();
    in.gas_mass = charge_gas_mass();
    charge_solid_contact(in.solid_contact, in.contact_speed);
  }
  if (par_.charge_burn.per_region) in.regions = region_burn_inputs();
  const BurnStep b = par_.charge_burn.step(in);
  if (!(b.mass >= 0 && std::isfinite(b.heat) && std::isfinite(b.mass) &&
        std::isfinite(b.contact_heat)))
    throw Error(fmt::format(
        "fluid: the charge's burn gave heat {} J (and {} J at the solids) and gas mass {} kg at "
        "t = {} s",
        b.heat, b.contact_heat, b.mass, time_));
  heat_step_ = b.heat, mass_step_ = b.mass, contact_heat_step_ = b.contact_heat;
  if (par_.charge_burn.per_region) take_region_burn(b);
}

// Heated gas is lighter at a given pressure: move the charge's adiabat so that its mass is what
// it was before the step plus what the burn made (the heat alone adds energy, not mass).
void Solver::conserve_charge_mass(double mass_target) {
  const double mass_after = charge_gas_mass();
  if (mass_after > 0 && mass_target > 0) rho_charge0_ *= mass_target / mass_after;
  update_properties();
  heat_released_ += heat_step_ + contact_heat_step_;
  mass_added_ += mass_step_;
  for (std::size_t r = 0; r < region_mass_step_.size(); ++r)
    region_mass_added_[r] += region_mass_step_[r];
}

// An exact sum: it sets the charge's adiabat (a physics input).
double Solver::charge_gas_mass() const {
  ExactSum m;
  for_owned([&](int i, int j, int k, std::size_t c) {
    const double tc = f_.tag[c];
    if (f_.solid[c] || tc <= 0) return;
    const double p = std::max(f_.p[c], kPressureFloor);
    m += tc * (1 - f_.alpha[c]) * f_.eps[c] * grid_.volume(i, j, k) * rho_charge0_ *
         std::pow(p / p_charge0_, 1.0 / par_.charge.gamma);
  });
  return comm_.sum(m);
}

}  // namespace uwb::fluid
