#include "uwblast/scenario/blast/charge.hpp"

#include <fmt/format.h>

#include "uwblast/core/error.hpp"
#include "uwblast/core/log.hpp"
#include "uwblast/scenario/blast/charge_model.hpp"
#include "uwblast/scenario/blast/setup.hpp"

namespace uwb::scenario::blast {

double gas_constant(const Explosive& x) {
  constexpr double kMolarVolumeSTP = 22.414e-3;  // m^3/mol at 0 °C, 1 atm
  constexpr double kR = 8.314462618;             // J/(mol K)
  // Moles of gas per kg of charge from the STP gas yield; molar mass of the gaseous products.
  const double mol_per_kg = (x.gas_yield * 1e3) / kMolarVolumeSTP;  // gas_yield is m^3 per g
  const double molar_mass = x.gas_mass_fraction / mol_per_kg;       // kg/mol
  return kR / molar_mass;
}

ChargeState charge_state(const Explosive& x, double mass, double eta, double gas_volume) {
  if (!(mass > 0 && eta > 0 && gas_volume > 0))
    throw Error("charge: mass, eta and gas (pore) volume must be positive");
  ChargeState s{};
  s.energy = eta * mass * x.heat_of_explosion;
  s.gas_mass = x.gas_mass_fraction * mass;
  s.gas_volume = gas_volume;
  s.pressure = (x.gamma - 1) * s.energy / s.gas_volume;
  s.density = s.gas_mass / s.gas_volume;
  s.gas_constant = gas_constant(x);
  s.temperature = s.pressure / (s.density * s.gas_constant);
  return s;
}

void ChargeLoad::add_region(const BlastSetup& b, fluid::FluidParams& fp) {
  fluid::GasRegion r;
  r.shape = fluid::GasRegion::Shape::Cylinder;
  const Box cb = b.geom.charge_region_bounds();
  r.center = cb.center();
  r.radius = b.geom.charge_radius;
  r.height = cb.hi.z - cb.lo.z;
  r.pressure = fp.p_atm + fp.gauge_pressure, r.temperature = fp.T_air;  // until place()
  fp.charge = {b.explosive.gamma, gas_constant(b.explosive)};
  fp.gas_regions.push_back(r);
}

ChargeLoad ChargeLoad::place(const BlastSetup& b, cfddem::CoupledDriver& drv,
                             fluid::Solver& fluid) {
  drv.prime_fraction();  // no-op if primed: the pores are the eps of the run's first interval
  const fluid::ChargeFill fill = fluid.charge_fill();
  if (fill.cells == 0 || !(fill.pore_volume > 0))
    throw Error(
        "blast: the charge region reaches no open fluid cell; refine the grid or enlarge "
        "bench.charge_radius");
  ChargeLoad q;
  q.region_volume = fill.region_volume, q.pore_volume = fill.pore_volume, q.cells = fill.cells;
  q.state = charge_state(b.explosive, b.charge_mass, b.eta, q.pore_volume);
  q.model = b.charge_model;
  q.burn_time = b.charge_model == "constant_burn" ? b.charge_params.burn_time : 0;
  const ChargeStart start = charge_models()
                                .make(b.charge_model, b.charge_params)
                                ->start(q.state, b.explosive.gamma, q.pore_volume, fluid);
  q.pressure = start.pressure, q.state.energy = start.energy;
  q.heat_to_come = start.heat_to_come, q.mass_to_come = start.mass_to_come;
  q.temperature = q.pressure / (start.density * q.state.gas_constant);
  // The Vieille burn does not use eta (its products bring their own energy): not in its line.
  const std::string eta =
      b.charge_model == "vieille" ? std::string() : fmt::format(", eta {:.3f}", b.eta);
  log::info(
      "blast: charge {:.2f} g{} ({}): E = {:.0f} J in {:.3g} cm^3 of pores ({:.3g} cm^3 "
      "region, {} cells): p0 = {:.3g} MPa, T0 = {:.0f} K{}",
      b.charge_mass * 1e3, eta, b.charge_model, q.state.energy, q.pore_volume * 1e6,
      q.region_volume * 1e6, q.cells, q.pressure * 1e-6, q.temperature, start.description);
  return q;
}

nlohmann::json ChargeLoad::summary(double charge_mass, double eta, double heat_released,
                                   double mass_added) const {
  // The share burnt by the gas made where the burn makes gas (a heat loss leaves it alone).
  const double burnt = mass_to_come > 0   ? mass_added / mass_to_come
                       : heat_to_come > 0 ? heat_released / heat_to_come
                                          : 1.0;
  nlohmann::json s = {{"charge_model", model},
                      {"charge_energy_J", state.energy},
                      {"charge_pressure_Pa", pressure},
                      {"charge_temperature_K", temperature},
                      {"charge_burn_time_s", burn_time},
                      {"charge_heat_released_J", heat_released},
                      {"charge_burnt_fraction", burnt},
                      {"charge_pore_volume_m3", pore_volume},
                      {"charge_mass_g", charge_mass * 1e3}};
  if (model != "vieille") s["eta"] = eta;  // the Vieille burn's products bring their own energy
  return s;
}

}  // namespace uwb::scenario::blast
