#pragma once
// The DEM verification cases (internal): each returns its checks.
#include <vector>

#include "uwblast/core/validation.hpp"
#include "uwblast/dem/system.hpp"

namespace uwb::dem::verify {

/// The bench materials (SPEC 1): E = 2.12e10 Pa, nu = 0.25; one material, index 0.
System bench_system(Params p, Interaction in);

std::vector<validation::Check> hertz_impact();
std::vector<validation::Check> restitution();
std::vector<validation::Check> friction_incline();
std::vector<validation::Check> rolling_friction();
std::vector<validation::Check> free_rotation();
std::vector<validation::Check> elastic_gas();
std::vector<validation::Check> stack_at_rest();

}  // namespace uwb::dem::verify
