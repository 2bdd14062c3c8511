#include "uwblast/scenario/blast/charge.hpp"

#include "uwblast/core/error.hpp"

namespace uwb::scenario::blast {

ChargeState charge_state(const Explosive& x, double mass, double eta, double region_volume,
                         double pore_fraction) {
  if (!(mass > 0 && eta > 0 && region_volume > 0 && pore_fraction > 0 && pore_fraction <= 1))
    throw Error("charge: mass, eta, region volume and pore fraction must be positive");
  constexpr double kMolarVolumeSTP = 22.414e-3;  // m^3/mol at 0 °C, 1 atm
  constexpr double kR = 8.314462618;             // J/(mol K)
  ChargeState s{};
  s.energy = eta * mass * x.heat_of_explosion;
  s.gas_mass = x.gas_mass_fraction * mass;
  s.gas_volume = region_volume * pore_fraction;
  s.pressure = (x.gamma - 1) * s.energy / s.gas_volume;
  s.density = s.gas_mass / s.gas_volume;
  // Moles of gas per kg of charge from the STP gas yield; molar mass of the gaseous products.
  const double mol_per_kg = (x.gas_yield * 1e3) / kMolarVolumeSTP;  // gas_yield is m^3 per g
  const double molar_mass = x.gas_mass_fraction / mol_per_kg;       // kg/mol
  s.gas_constant = kR / molar_mass;
  s.temperature = s.pressure / (s.density * s.gas_constant);
  return s;
}

}  // namespace uwb::scenario::blast
