#include "uwblast/scenario/field/explosive.hpp"

#include <fmt/format.h>

#include "uwblast/core/error.hpp"

namespace uwb::scenario::field {

namespace {
// gamma 1.25: the value Cole uses for the expanding products of a bubble, kept for all three.
const std::vector<Explosive>& table() {
  static const std::vector<Explosive> t = {
      {"black_powder", 3.0e6, 0.27, 0.43, 1.25, 1000, false,
       "Q 2.7-3.1 MJ/kg (Cooper, Explosives Engineering, 1996); 0.27 m^3/kg of gas, 43 % of the "
       "products gaseous (Urbanski, Chemistry and Technology of Explosives, vol. 3); poured "
       "grains about 1 g/cm^3; it deflagrates (Vieille's burn, the charge issue)"},
      {"anfo", 3.8e6, 0.97, 1.0, 1.25, 820, true,
       "ANFO 94/6: Q 3.7-3.9 MJ/kg, about 0.97 m^3/kg of gas, poured 0.80-0.85 g/cm^3 (Persson, "
       "Holmberg & Lee, Rock Blasting and Explosives Engineering, 1994)"},
      {"emulsion", 2.9e6, 0.95, 1.0, 1.25, 1200, true,
       "bulk emulsion: Q 2.6-3.2 MJ/kg, about 0.95 m^3/kg of gas with its water, 1.15-1.25 "
       "g/cm^3 (Persson, Holmberg & Lee 1994)"},
  };
  return t;
}
}  // namespace

double Explosive::relative_weight_strength() const {
  return 100 * heat_of_explosion / explosive("anfo").heat_of_explosion;
}

const Explosive& explosive(const std::string& name) {
  for (auto& x : table())
    if (x.name == name) return x;
  throw Error(fmt::format("unknown explosive \"{}\": allowed are {}", name,
                          fmt::join(explosive_names(), ", ")));
}

std::vector<std::string> explosive_names() {
  std::vector<std::string> n;
  for (auto& x : table()) n.push_back(x.name);
  return n;
}

}  // namespace uwb::scenario::field
