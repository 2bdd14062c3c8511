#pragma once
// How a charge's energy enters its gas: the models of the "charge model" registry, chosen by
// `charge.model`. A model starts the solver's charge gas from the state of the region's pores
// (ChargeState: the whole energy E = eta m Q in the pore volume) and says what it did. A new
// model: one file charge_<name>.cpp with its factory, one line in charge_models.cpp.
#include <memory>
#include <string>

#include "uwblast/core/registry.hpp"
#include "uwblast/fluid/solver.hpp"

namespace uwb::scenario::blast {

struct ChargeState;

/// What a model set in the solver at t = 0 (the gas state, and its burn with
/// fluid::Solver::set_charge_burn where the charge burns).
struct ChargeStart {
  double pressure = 0;      // the gas's pressure at t = 0, Pa
  double density = 0;       // the gas's density at t = 0, kg/m^3
  double energy = 0;        // J the gas holds once the charge has burnt (without expansion)
  double heat_to_come = 0;  // J of that the burn adds after t = 0 (0: all in the gas)
  double mass_to_come = 0;  // kg of gas the burn makes after t = 0 (0: it only heats)
  std::string description;  // for the log, e.g. "345 J burnt over 2.5 ms"
};

class ChargeModel {
 public:
  virtual ~ChargeModel() = default;
  virtual ChargeStart start(const ChargeState& s, double gamma, double pore_volume,
                            fluid::Solver& fluid) const = 0;
};

/// Model parameters from the case ([charge]).
struct ChargeModelParams {
  double burn_time = 0;  // s (constant_burn)
  // vieille: grains of this diameter burn from their surface at r = a (p / 0.1 MPa)^n; the
  // products are made at the flame temperature.
  double grain_diameter = 0;      // m
  double burn_rate = 0;           // a, m/s at 0.1 MPa
  double burn_rate_exponent = 0;  // n
  double flame_temperature = 0;   // K
  // vieille: the products lose heat to the blocks they wet (charge.heat_loss), of size d, at the
  // wall temperature (docs/theory.md, "Heat loss to the blocks").
  bool heat_loss = false;
  double block_size = 0.01;          // m
  double wall_temperature = 293.15;  // K
};

const ModelRegistry<ChargeModel, const ChargeModelParams&>& charge_models();

}  // namespace uwb::scenario::blast
