#include "uwblast/fluid/verification.hpp"

#include <cmath>

#include "uwblast/fluid/rayleigh_plesset.hpp"

namespace uwb::fluid {
namespace {

using validation::Check;

// The bubble ODE itself, against closed forms: Rayleigh's empty-cavity collapse time and the
// energy balance of an adiabatic gas bubble at its maximum radius.
std::vector<Check> rayleigh_plesset_checks() {
  std::vector<Check> out;
  {
    BubbleParams p;
    p.R0 = 0.05, p.rho = 998, p.p_inf = 1e5, p.p_gas0 = 1e-3, p.gamma = 1.4;
    const double tc = rayleigh_collapse_time(p.R0, p.rho, p.p_inf - p.p_gas0);
    auto r = integrate_bubble(p, 2 * tc, 1e-10, false, 1e-3 * p.R0);
    out.push_back(Check::rel("fluid.rayleigh_plesset.collapse_time", r.samples.back().t * 1e3,
                             tc * 1e3, 1e-3, "ms"));
  }
  {
    BubbleParams p;  // the OpenFOAM peer's tank charge: 10 bar, 64 cm^3, 0.3 m deep
    p.R0 = std::cbrt(64e-6 * 3 / (4 * M_PI)), p.p_gas0 = 1e6, p.p_inf = 102933, p.rho = 996.5;
    auto r = integrate_bubble(p, 0.05, 1e-10, true);
    out.push_back(Check::rel("fluid.rayleigh_plesset.max_radius", r.R_max * 1e3,
                             energy_balance_max_radius(p) * 1e3, 1e-4, "mm"));
    // Keller–Miksis with a very stiff liquid must reduce to Rayleigh–Plesset.
    BubbleParams k = p;
    k.sound_speed = 1e7;
    auto rk = integrate_bubble(k, 0.05, 1e-10, true);
    out.push_back(Check::rel("fluid.keller_miksis.incompressible_limit", rk.first_period * 1e3,
                             r.first_period * 1e3, 1e-4, "ms"));
  }
  return out;
}

}  // namespace

void register_flow_validation(validation::Registry& reg);  // verification_flow.cpp

void register_validation(validation::Registry& reg) {
  register_flow_validation(reg);
  reg.add({"fluid.rayleigh_plesset", "bubble ODE against Rayleigh collapse and energy balance",
           true, rayleigh_plesset_checks});
}

}  // namespace uwb::fluid
