#pragma once
// Verification cases of the CFD–DEM coupling (`uwblast validate --only coupling`).
#include <vector>

#include "uwblast/core/validation.hpp"

namespace uwb::scenario {

/// Registers coupling.fluid_fraction, .pressure_gradient, .momentum_balance, .ergun,
/// .settling and .fluidization.
void register_coupling_validation(validation::Registry& reg);

namespace coupled {
// Cases computed with the coupling library and prescribed flows (verify_prescribed.cpp).
std::vector<validation::Check> fluid_fraction_checks();
std::vector<validation::Check> pressure_gradient_prescribed_checks();
std::vector<validation::Check> momentum_balance_prescribed_checks();
std::vector<validation::Check> ergun_checks();
// Cases with the real fluid solver and DEM (verify_solvers.cpp).
std::vector<validation::Check> still_water_checks();
std::vector<validation::Check> momentum_balance_solver_checks();
std::vector<validation::Check> settling_checks();
std::vector<validation::Check> fluidization_checks();
}  // namespace coupled

}  // namespace uwb::scenario
