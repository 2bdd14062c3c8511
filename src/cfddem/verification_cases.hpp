#pragma once
// The coupling verification cases, one function each (registered in verification.cpp).
#include <vector>

#include "uwblast/core/validation.hpp"

namespace uwb::cfddem {

// The water and the blocks of the cases (the study's: water at 20 C, mortar of 2100 kg/m^3).
inline constexpr double kRhoWater = 998, kMuWater = 1e-3, kRhoBlock = 2100, kGravity = 9.81;

// Cases computed with the coupling library and prescribed flows (verify_prescribed.cpp).
std::vector<validation::Check> fluid_fraction_checks();
std::vector<validation::Check> pressure_gradient_prescribed_checks();
std::vector<validation::Check> momentum_balance_prescribed_checks();
std::vector<validation::Check> ergun_checks();
// Cases with the real fluid solver and DEM (verify_solvers.cpp).
std::vector<validation::Check> still_water_checks();
std::vector<validation::Check> momentum_balance_solver_checks();
std::vector<validation::Check> settling_checks();
std::vector<validation::Check> added_mass_checks();
std::vector<validation::Check> fluidization_checks();

/// The fluidization rig (verify_bed.cpp); the defaults are the verification case.
struct FluidizationRig {
  int width_d = 6;              // square column side, sphere diameters (= cells across)
  int spheres = 1000;           // d = 10 mm, 2100 kg/m^3: about 24 layers at porosity 0.42
  double pour_height = 0.85;    // m, top of the random pour (and of the fluid grid)
  double youngs_modulus = 1e8;  // Pa: soft enough for a 16 us step, stiff enough that the
                                // bed's elastic decompression is small (0.05 d at U_mf)
  double wall_friction = 0.0;   // sphere-wall mu_s (smooth walls; 0.5 = the blocks' value)
  double settle_time = 1.5;     // s, frictionless settling in still water before the ramp
  double ramp_from = 0.7, ramp_to = 1.3;  // U ramped between these x Ergun's U_mf ...
  double ramp_rate = 1.0 / 6.0;           // ... at this many U_mf per second
};
struct FluidizationResult {
  int spheres = 0;
  double height = 0;             // packed bed height 2 <z>, m
  double eps_bulk = 0;           // porosity of the middle half of the bed
  double eps_mean = 0;           // 1 - solid volume / (area x height)
  double umf_ergun = 0;          // Ergun's U_mf at eps_bulk, m/s
  double plateau_dp = 0;         // buoyant weight / area, Pa
  double plateau_measured = 0;   // mean dynamic pressure drop of the fluidized bed, Pa
  double u_first_carried = 0;    // U of the first sample whose dp carries the bed (0: none)
  double u_top_rise = 0;         // U at which the top 25 spheres have risen by d/4 (0: none)
  double umf_pressure_drop = 0;  // fixed-bed branch meets the plateau, m/s
  double umf_expansion = 0;      // expanded branch of H(U) meets the fixed branch, m/s
};
FluidizationResult run_fluidization(const FluidizationRig& rig);
}  // namespace uwb::cfddem
