#pragma once
// The charge as a high-pressure gas region (SPEC 2.3): the explosive is not detonated in the
// code; its gas products are placed at t = 0 with the energy E = eta m Q.
#include <nlohmann/json.hpp>

#include "uwblast/cfddem/driver.hpp"
#include "uwblast/fluid/solver.hpp"

namespace uwb::scenario::blast {

struct BlastSetup;

/// Explosive properties; defaults are black powder (sources in docs/theory.md, "Charge").
struct Explosive {
  double heat_of_explosion = 3.0e6;  // Q, J/kg (2.7–3.1 MJ/kg for black powder; Cooper 1996)
  double gas_yield = 0.27e-3;        // m^3 of gas at STP per g of charge: 0.27 L/g (Urbanski 1967)
  double gas_mass_fraction = 0.43;   // of the charge mass that is gaseous (56 % solid residue)
  double gamma = 1.25;               // heat-capacity ratio of the hot products
};

struct ChargeState {
  double energy;        // E = eta m Q, J
  double gas_mass;      // kg
  double gas_volume;    // V_gas, m^3: the region's pore volume
  double pressure;      // p0 = (gamma - 1) E / V_gas, Pa
  double density;       // gas density, kg/m^3
  double gas_constant;  // specific gas constant of the products, J/(kg K)
  double temperature;   // p0 / (rho R), K
};

/// Specific gas constant of the explosive's gaseous products, J/(kg K).
double gas_constant(const Explosive& x);

/// Initial gas state of a charge of `mass` kg whose energy fraction `eta` goes into the bubble,
/// filling `gas_volume` m^3 (the region's pores: the blocks overlap it).
ChargeState charge_state(const Explosive& x, double mass, double eta, double gas_volume);

/// The charge of a shot as one object: its region, the pore volume the blocks leave in it, the
/// gas state and (for a burning charge) the heat released over the burn. The region and its
/// pores are the fluid solver's own (its sub-sampled fill, the driver's fluid fraction), the
/// ambient pressure the solver's water column; each is computed there, once.
///
///   ChargeLoad::add_region(b, fp);  // the region's shape, before the solver is built
///   fluid::Solver fluid(grid, fp);
///   cfddem::CoupledDriver drv(dem, fluid, opt);
///   const ChargeLoad q = ChargeLoad::place(b, drv, fluid);
struct ChargeLoad {
  ChargeState state{};                   // energy: what the model puts into the gas in all
  double pressure = 0, temperature = 0;  // the gas the fluid starts with, Pa, K
  double heat_to_come = 0;               // J the burn adds after t = 0 (none: all in the gas)
  double mass_to_come = 0;               // kg of gas the burn makes after t = 0
  double region_volume = 0;              // m^3
  double pore_volume = 0;                // m^3
  std::size_t cells = 0;                 // fluid cells the region reaches
  std::string model;                     // charge.model
  double burn_time = 0;                  // s (constant_burn; else 0)

  /// The charge region (a cylinder on the hole axis) and the products' gas constants into the
  /// fluid parameters; its state is a placeholder (the ambient air's) until place().
  static void add_region(const BlastSetup& b, fluid::FluidParams& fp);
  /// Primes the driver's fluid fraction (the eps the run starts with), then puts the gas state
  /// from the solver's region and pores into `fluid` (the driver's): all the energy in the gas,
  /// or, when the charge burns, the gas at the ambient pressure of the water column with the
  /// rest of the energy as heat.
  static ChargeLoad place(const BlastSetup& b, cfddem::CoupledDriver& drv, fluid::Solver& fluid);
  /// summary.json's charge keys (heat_released: what the solver actually released).
  /// heat_released: the net heat (a loss counted); mass_added: the gas the burn made, kg.
  nlohmann::json summary(double charge_mass, double eta, double heat_released,
                         double mass_added) const;
};

}  // namespace uwb::scenario::blast
