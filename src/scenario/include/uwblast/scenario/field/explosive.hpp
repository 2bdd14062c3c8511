#pragma once
// Explosives by name, for the field-scale bench (docs/theory.md, "Field-scale inputs"): the
// properties a charge needs (heat, gas, gamma, loading density, detonation or burn) and its
// strength relative to ANFO (Kuz-Ram) and to TNT (Cole's bubble similitude). Typical values of
// the product class; a product's data sheet overrides them through the case keys.
#include <string>
#include <vector>

#include "uwblast/scenario/blast/charge.hpp"

namespace uwb::scenario::field {

/// TNT's heat of explosion, the unit of TNT-equivalent mass: 4.184 MJ/kg.
inline constexpr double kTntHeat = 4.184e6;

struct Explosive {
  std::string name;
  double heat_of_explosion;  // Q, J/kg
  double gas_yield;          // gas volume at STP, m^3 per kg of explosive
  double gas_mass_fraction;  // gaseous share of the products by mass
  double gamma;              // heat-capacity ratio of the expanding products
  double density;            // loading density in the hole, kg/m^3
  bool detonates;            // true: all the gas at once; false: it deflagrates (a burn)
  std::string source;

  /// Mass of TNT with the same heat of explosion, kg.
  double tnt_equivalent(double mass) const { return mass * heat_of_explosion / kTntHeat; }
  /// Weight strength relative to ANFO = 100, by heat of explosion (Kuz-Ram's E).
  double relative_weight_strength() const;
  /// Its products as the charge model takes them (gas yield per gram).
  blast::Explosive products() const {
    return {heat_of_explosion, gas_yield * 1e-3, gas_mass_fraction, gamma};
  }
};

/// The explosive of that name; an unknown name is an Error that lists the known ones.
const Explosive& explosive(const std::string& name);
std::vector<std::string> explosive_names();

}  // namespace uwb::scenario::field
