// charge.model = "vieille": black powder deflagrates from the surface of its grains at Vieille's
// rate r = a (p / 0.1 MPa)^n, and the products leave the grain hot, at the flame temperature:
// the burn makes gas mass and its energy together (docs/theory.md, "Charge: Vieille burn").
// The gas region starts with products at the water's pressure and the flame temperature (the
// region has to hold some gas); they count as the first part of the charge burnt.
#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "uwblast/core/error.hpp"
#include "uwblast/scenario/blast/charge.hpp"
#include "uwblast/scenario/blast/charge_model.hpp"
#include "uwblast/scenario/blast/grain_burn.hpp"

namespace uwb::scenario::blast {

double GrainBurn::gas_made(double pressure, double made, double dt) const {
  const double z = std::min(1.0, (gas_at_start + made) / gas_mass);
  if (z >= 1) return 0;
  const double r = rate * std::pow(std::max(pressure, 0.0) / kReferencePressure, exponent);
  const double xi = std::cbrt(1 - z);
  const double xi_next = std::max(0.0, xi - r * dt / grain_radius);
  return gas_mass * (xi * xi * xi - xi_next * xi_next * xi_next);
}

fluid::BurnStep GrainBurn::operator()(const fluid::BurnInput& in) const {
  fluid::BurnStep s;
  s.mass = gas_made(in.pressure, in.mass_added, in.dt);
  s.heat = s.mass * heat_per_kg;
  return s;
}

fluid::BurnStep RegionGrainBurns::operator()(const fluid::BurnInput& in) const {
  fluid::BurnStep s;
  for (std::size_t r = 0; r < in.regions.size(); ++r) {
    const GrainBurn& g = regions.at(r);
    const double dm = g.gas_made(in.regions[r].pressure, in.regions[r].mass_added, in.dt);
    s.region_mass.push_back(dm);
    s.region_heat.push_back(dm * g.heat_per_kg);
  }
  return s;
}

namespace {

// Transport properties of hot black-powder products (CO2, N2, CO, H2O at 1500-2300 K, orders):
// thermal conductivity, viscosity and Prandtl number.
constexpr double kGasConductivity = 0.12;  // W/(m K)
constexpr double kGasViscosity = 6e-5;     // Pa s
constexpr double kGasPrandtl = 0.7;

/// The charge gas's heat to the blocks it wets over a step: h S (T - T_w) with S = (6/d) times
/// the solid volume in the gas's cells and h = Nu k / d from Wakao & Kaguei's packed-bed
/// correlation Nu = 2 + 1.1 Pr^(1/3) Re^0.6 (Re = rho u d / mu at the gas's mean speed there);
/// T from the gas's mean state, T = p V / (m R). Integrated exactly over the step at fixed h S:
/// the gas never cools below T_w.
struct BlockCooling {
  double d, wall_temperature, gas_constant, cv;

  double heat_lost(const fluid::BurnInput& in) const {
    if (!(in.gas_mass > 0 && in.gas_volume > 0 && in.solid_contact > 0)) return 0;
    const double T = in.pressure * in.gas_volume / (in.gas_mass * gas_constant);
    if (!(T > wall_temperature)) return 0;
    const double re = in.gas_mass / in.gas_volume * in.contact_speed * d / kGasViscosity;
    const double nu = 2 + 1.1 * std::cbrt(kGasPrandtl) * std::pow(re, 0.6);
    const double hs = nu * kGasConductivity / d * (6 / d) * in.solid_contact;  // W/K
    const double c = in.gas_mass * cv;                                         // J/K
    return c * (T - wall_temperature) * -std::expm1(-hs * in.dt / c);
  }
};

struct CooledGrainBurn {
  GrainBurn burn;
  BlockCooling cooling;
  fluid::BurnStep operator()(const fluid::BurnInput& in) const {
    fluid::BurnStep s = burn(in);
    s.contact_heat = -cooling.heat_lost(in);  // in the pores, where the gas meets the blocks
    return s;
  }
};

class VieilleCharge final : public ChargeModel {
 public:
  explicit VieilleCharge(const ChargeModelParams& p) : p_(p) {}
  ChargeStart start(const ChargeState& s, double gamma, double pore_volume,
                    fluid::Solver& fluid) const override {
    const double R = s.gas_constant, T = p_.flame_temperature;
    const double p_amb = fluid.charge_fill().ambient_pressure;
    ChargeStart out;
    out.density = p_amb / (R * T);
    out.pressure = fluid.start_charge(out.density, 0.0);  // 0: the ambient pressure
    const double at_start = out.pressure * pore_volume / (R * T);
    if (!(at_start < s.gas_mass))
      throw Error(fmt::format(
          "blast: charge.model = vieille: the charge's {:.3g} g of gas do not fill its region's "
          "{:.3g} cm^3 of pores at the ambient {:.3g} Pa and {:.0f} K; raise charge.mass or "
          "make the region (bench.charge_radius) smaller",
          s.gas_mass * 1e3, pore_volume * 1e6, out.pressure, T));
    const double heat_per_kg = R / (gamma - 1) * T;
    out.energy = s.gas_mass * heat_per_kg;
    out.heat_to_come = (s.gas_mass - at_start) * heat_per_kg;
    out.mass_to_come = s.gas_mass - at_start;
    const GrainBurn grains{s.gas_mass,   at_start,
                           heat_per_kg,  0.5 * p_.grain_diameter,
                           p_.burn_rate, p_.burn_rate_exponent};
    if (p_.heat_loss)
      fluid.set_charge_burn(
          {CooledGrainBurn{grains, {p_.block_size, p_.wall_temperature, R, R / (gamma - 1)}}, true,
           false});
    else
      fluid.set_charge_burn({grains, false, false});
    const double t_burn = 0.5 * p_.grain_diameter / p_.burn_rate;
    out.description = fmt::format(
        ", products at {:.0f} K; grains of {:.2g} mm at {:.3g} mm/s (p / 0.1 MPa)^{:.2g} (burnt "
        "in {:.3g} ms at 0.1 MPa){}",
        T, p_.grain_diameter * 1e3, p_.burn_rate * 1e3, p_.burn_rate_exponent, t_burn * 1e3,
        p_.heat_loss ? fmt::format("; cooling on the {:.3g} mm blocks at {:.0f} K",
                                   p_.block_size * 1e3, p_.wall_temperature)
                     : std::string());
    return out;
  }

 private:
  ChargeModelParams p_;
};

}  // namespace

std::unique_ptr<ChargeModel> make_vieille_charge(const ChargeModelParams& p) {
  if (!(p.grain_diameter > 0 && p.burn_rate > 0 && p.burn_rate_exponent >= 0 &&
        p.flame_temperature > 0))
    throw Error(
        "charge.model = vieille needs charge.grain_diameter > 0, charge.burn_rate > 0, "
        "charge.burn_rate_exponent >= 0 and charge.flame_temperature > 0");
  return std::make_unique<VieilleCharge>(p);
}

}  // namespace uwb::scenario::blast
