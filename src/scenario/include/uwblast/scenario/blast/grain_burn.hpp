#pragma once
// Black powder's grains burning at Vieille's rate r = a (p / 0.1 MPa)^n, the products made at
// the flame temperature (docs/theory.md, "Charge: Vieille burn"): the laboratory's charge and
// each hole of a field row burn so.
#include <string>
#include <vector>

#include "uwblast/core/config.hpp"
#include "uwblast/core/schema.hpp"
#include "uwblast/fluid/params.hpp"
#include "uwblast/scenario/blast/charge_model.hpp"

namespace uwb::scenario::blast {

/// The burn of spherical grains as a pure function of the gas made so far (so that a restart
/// repeats it): the unburnt radius fraction xi = (1 - z)^(1/3) of the burnt fraction z recedes
/// by r dt / (d/2) over a step at the step's starting pressure (exact at constant pressure).
struct GrainBurn {
  static constexpr double kReferencePressure = 1e5;  // Pa: the burn rate a is given at 0.1 MPa
  double gas_mass;                                   // kg, of the whole charge
  double gas_at_start;                               // kg, in the region when it fills
  double heat_per_kg;                                // J/kg: c_v T_flame
  double grain_radius;                               // m
  double rate, exponent;                             // a (m/s at 0.1 MPa), n

  /// kg of gas the grains make over dt at `pressure`, `made` kg made so far since the fill.
  double gas_made(double pressure, double made, double dt) const;
  fluid::BurnStep operator()(const fluid::BurnInput& in) const;
};

/// One grain burn for each gas region (fluid::ChargeBurn::per_region): the holes of a row, each
/// burning its own charge at its own bubble's pressure from when it fires.
struct RegionGrainBurns {
  std::vector<GrainBurn> regions;  // in firing order
  fluid::BurnStep operator()(const fluid::BurnInput& in) const;
};

/// The grains' keys (diameter, Vieille's a and n, the flame temperature) into section `s`, each
/// doc starting with `when` (the setting they apply to); read back into `p`'s grain fields.
void declare_grain_burn_keys(config::Section& s, const std::string& when);
void read_grain_burn_keys(const config::Table& s, ChargeModelParams& p);

}  // namespace uwb::scenario::blast
