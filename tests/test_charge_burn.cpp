// charge.model = vieille in a closed rigid box of charge gas: the solver's pressure against the
// burn's own ODE (grains receding at r = a (p / 0.1 MPa)^n, gas made at the flame temperature,
// p = R T_f m(t) / V in a box that cannot expand), integrated here with RK4.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "uwblast/core/error.hpp"
#include "uwblast/fluid/solver.hpp"
#include "uwblast/scenario/blast/charge.hpp"
#include "uwblast/scenario/blast/charge_model.hpp"
#include "uwblast/scenario/blast/grain_burn.hpp"

namespace {

using namespace uwb;
using namespace uwb::scenario::blast;

struct Box {
  fluid::FluidParams par;
  double v_gas = 0.5 * 1e-3;  // eps 0.5 of a 0.1 m cube
  Box() {
    par.gravity = {0, 0, 0};
    par.water_level = -1;  // no water
    par.boundary.fill(fluid::Boundary::Wall);
    par.dt_max = 2e-6;
    par.pressure_strain_tol = 1e-13;
    fluid::GasRegion g;
    g.shape = fluid::GasRegion::Shape::Box;
    g.center = {0.05, 0.05, 0.05};
    g.size = {0.2, 0.2, 0.2};
    g.pressure = 1e5, g.temperature = 2300;
    par.gas_regions.push_back(g);
    Explosive bp;
    par.charge = {bp.gamma, gas_constant(bp)};
  }
  std::unique_ptr<fluid::Solver> solver() const {
    auto s =
        std::make_unique<fluid::Solver>(Grid::uniform({0, 0, 0}, {0.1, 0.1, 0.1}, {4, 4, 4}), par);
    std::fill(s->eps().begin(), s->eps().end(), 0.5);
    return s;
  }
};

// The box's pressure from the ODE of the unburnt radius fraction xi: dxi/dt = -r(p) / r_grain,
// m = m_0 + (m_gas - m_0 at its own xi_0)... written for the burnt fraction z = 1 - xi^3.
double ode_pressure(double t_end, double m_gas, double z0, double RT, double v, double a, double n,
                    double r_grain) {
  auto rate = [&](double xi) {
    const double z = 1 - xi * xi * xi;
    const double p = RT * m_gas * z / v;
    return -a * std::pow(p / 1e5, n) / r_grain;
  };
  double xi = std::cbrt(1 - z0);
  const int steps = 20000;
  const double h = t_end / steps;
  for (int i = 0; i < steps && xi > 0; ++i) {
    const double k1 = rate(xi), k2 = rate(xi + 0.5 * h * k1), k3 = rate(xi + 0.5 * h * k2),
                 k4 = rate(xi + h * k3);
    xi = std::max(0.0, xi + h / 6 * (k1 + 2 * k2 + 2 * k3 + k4));
  }
  return RT * m_gas * (1 - xi * xi * xi) / v;
}

TEST(ChargeBurn, VieilleInAClosedBoxFollowsItsOde) {
  const Box box;
  auto fluid = box.solver();
  Explosive bp;
  const double mass = 10e-3;  // 4.3 g of gas: 4.6 MPa once burnt in the box
  ChargeState s = charge_state(bp, mass, 1.0, box.v_gas);
  ChargeModelParams p;
  p.grain_diameter = 0.6e-3, p.burn_rate = 0.01, p.burn_rate_exponent = 0.5;
  p.flame_temperature = 2300;
  const ChargeStart start =
      charge_models().make("vieille", p)->start(s, bp.gamma, box.v_gas, *fluid);
  // The gas region starts at the box's ambient pressure (the outlet's, no water column).
  EXPECT_NEAR(start.pressure, box.par.p_atm, 1e-9 * box.par.p_atm);
  const double RT = s.gas_constant * p.flame_temperature;
  const double m0 = start.pressure * box.v_gas / RT;
  EXPECT_NEAR(fluid->charge_gas_mass(), m0, 1e-9 * m0);
  // The products' energy c_v T_f per kg of gas: U = p V / (gamma - 1) once all has burnt.
  EXPECT_NEAR(start.energy, s.gas_mass * RT / (bp.gamma - 1), 1e-9 * start.energy);
  const double z0 = m0 / s.gas_mass;
  for (double t : {2e-3, 5e-3, 10e-3}) {
    while (fluid->time() < t - 1e-12) fluid->step(t - fluid->time());
    const double p_ode = ode_pressure(t, s.gas_mass, z0, RT, box.v_gas, p.burn_rate,
                                      p.burn_rate_exponent, 0.5 * p.grain_diameter);
    // Explicit in the step's starting pressure: first order in dt (2 us against a burn of ms).
    EXPECT_NEAR(fluid->charge_mean_pressure(), p_ode, 2e-3 * p_ode) << "t = " << t;
    // Made at T_f and never expanded: the gas stays at the flame temperature.
    const double m = fluid->charge_gas_mass();
    EXPECT_NEAR(fluid->charge_mean_pressure() * box.v_gas / (m * s.gas_constant),
                p.flame_temperature, 1e-6 * p.flame_temperature);
    EXPECT_NEAR(m, m0 + fluid->charge_mass_added(), 1e-9 * m);
  }
  // Burnt out (r >= 1 cm/s: the 0.3 mm radius is gone within 30 ms): all the gas, all its energy.
  while (fluid->time() < 40e-3 - 1e-12) fluid->step(40e-3 - fluid->time());
  EXPECT_NEAR(fluid->charge_gas_mass(), s.gas_mass, 1e-9 * s.gas_mass);
  EXPECT_NEAR(fluid->charge_mean_pressure(), RT * s.gas_mass / box.v_gas,
              1e-6 * RT * s.gas_mass / box.v_gas);
  EXPECT_NEAR(fluid->charge_heat_released(), start.heat_to_come, 1e-9 * start.heat_to_come);
}

// charge.heat_loss in the same box: the gas at rest (Nu = 2, h = 2 k / d) cools on the solid that
// half fills the box, S = (6 / d) (1 - eps) V, while the grains burn. The solver's pressure against
// the ODE of the unburnt radius fraction and the gas's energy U:
//   U' = c_v T_f m' - h S (U / (m c_v) - T_w),  p = (gamma - 1) U / V_gas.
TEST(ChargeBurn, HeatLossToTheBlocksFollowsItsOde) {
  const Box box;
  auto fluid = box.solver();
  Explosive bp;
  const double mass = 10e-3;
  ChargeState s = charge_state(bp, mass, 1.0, box.v_gas);
  ChargeModelParams p;
  p.grain_diameter = 0.6e-3, p.burn_rate = 0.01, p.burn_rate_exponent = 0.5;
  p.flame_temperature = 2300;
  p.heat_loss = true, p.block_size = 1e-3, p.wall_temperature = 293.15;
  const ChargeStart start =
      charge_models().make("vieille", p)->start(s, bp.gamma, box.v_gas, *fluid);
  const double R = s.gas_constant, cv = R / (bp.gamma - 1), v = box.v_gas;
  const double hs = 2 * 0.12 / p.block_size * (6 / p.block_size) * 0.5 * 1e-3;  // W/K
  const double m0 = start.pressure * v / (R * p.flame_temperature);
  // RK4 on (xi, U).
  double xi = std::cbrt(1 - m0 / s.gas_mass), U = m0 * cv * p.flame_temperature, t = 0;
  auto rates = [&](double x, double u, double& dx, double& du) {
    const double m = s.gas_mass * (1 - x * x * x);
    const double pr = (bp.gamma - 1) * u / v;
    dx = x > 0 ? -p.burn_rate * std::sqrt(pr / 1e5) / (0.5 * p.grain_diameter) : 0;
    const double dm = -3 * x * x * dx * s.gas_mass;
    du = cv * p.flame_temperature * dm - hs * (u / (m * cv) - p.wall_temperature);
  };
  const double h = 1e-7;
  for (double t_check : {2e-3, 5e-3, 10e-3}) {
    while (fluid->time() < t_check - 1e-12) fluid->step(t_check - fluid->time());
    for (; t < t_check - 1e-12; t += h) {
      double x1, u1, x2, u2, x3, u3, x4, u4;
      rates(xi, U, x1, u1);
      rates(xi + 0.5 * h * x1, U + 0.5 * h * u1, x2, u2);
      rates(xi + 0.5 * h * x2, U + 0.5 * h * u2, x3, u3);
      rates(xi + h * x3, U + h * u3, x4, u4);
      xi = std::max(0.0, xi + h / 6 * (x1 + 2 * x2 + 2 * x3 + x4));
      U += h / 6 * (u1 + 2 * u2 + 2 * u3 + u4);
    }
    const double p_ode = (bp.gamma - 1) * U / v;
    EXPECT_NEAR(fluid->charge_mean_pressure(), p_ode, 1e-3 * p_ode) << "t = " << t_check;
    // The gas is below the flame temperature: the loss is there, and it is the ODE's.
    const double T = fluid->charge_mean_pressure() * v / (fluid->charge_gas_mass() * R);
    const double T_ode = U / (s.gas_mass * (1 - xi * xi * xi) * cv);
    EXPECT_LT(T, 0.9 * p.flame_temperature);
    EXPECT_NEAR(T, T_ode, 1e-3 * T_ode) << "t = " << t_check;
  }
}

// The loss is an exchange with the solid: a box of gas without solid (eps = 1) loses nothing, and
// burns exactly as without the loss.
TEST(ChargeBurn, HeatLossNeedsSolidToWet) {
  const Box box;
  Explosive bp;
  double p_end[2];
  for (int loss = 0; loss < 2; ++loss) {
    auto fluid = box.solver();
    std::fill(fluid->eps().begin(), fluid->eps().end(), 1.0);
    ChargeState s = charge_state(bp, 10e-3, 1.0, 2 * box.v_gas);
    ChargeModelParams p;
    p.grain_diameter = 0.6e-3, p.burn_rate = 0.01, p.burn_rate_exponent = 0.5;
    p.flame_temperature = 2300, p.heat_loss = loss == 1, p.block_size = 1e-3;
    charge_models().make("vieille", p)->start(s, bp.gamma, 2 * box.v_gas, *fluid);
    while (fluid->time() < 3e-3 - 1e-12) fluid->step(3e-3 - fluid->time());
    p_end[loss] = fluid->charge_mean_pressure();
  }
  EXPECT_GT(p_end[0], 1e6);
  EXPECT_EQ(p_end[1], p_end[0]);
}

// A burn for each gas region (a field row's black-powder holes): two sealed boxes of pores side
// by side, each one hole's region, the left charge twice the right one. Each box's pressure
// follows its own charge's burn ODE: each hole burns at its own pressure and heats its own gas
// (one burn shared by the charge gas would give both boxes one pressure). (A delayed region
// fills water, and a sealed box of water has no pressure of its own: tests/field_small.sh
// fires the delayed burning hole.)
TEST(ChargeBurn, EachRegionBurnsItsOwnCharge) {
  fluid::FluidParams par = Box().par;
  par.gas_regions[0].center = {0.05, 0.05, 0.05};
  par.gas_regions[0].size = {0.1, 0.1, 0.1};
  fluid::GasRegion right = par.gas_regions[0];
  right.center.x = 0.175;
  par.gas_regions.push_back(right);
  par.obstacles.push_back({{0.1, 0, 0}, {0.125, 0.1, 0.1}});  // the wall between them
  fluid::Solver fluid(Grid::uniform({0, 0, 0}, {0.225, 0.1, 0.1}, {9, 4, 4}), par);
  std::fill(fluid.eps().begin(), fluid.eps().end(), 0.5);
  Explosive bp;
  const double v_gas = 0.5 * 1e-3, RT = gas_constant(bp) * 2300;
  const double p0 = fluid.start_charge(par.p_atm / RT, 0.0);
  const double at_start = p0 * v_gas / RT, a = 0.01, n = 0.5, r_grain = 0.3e-3;
  const double gas_mass[2] = {bp.gas_mass_fraction * 10e-3, bp.gas_mass_fraction * 5e-3};
  RegionGrainBurns burns;
  for (int k = 0; k < 2; ++k)
    burns.regions.push_back({gas_mass[k], at_start, RT / (bp.gamma - 1), r_grain, a, n});
  fluid.set_charge_burn({burns, false, true});
  auto box_pressure = [&](int i_lo) {  // the mean over a box's 4 x 4 x 4 cells
    double sum = 0;
    for (int k = 0; k < 4; ++k)
      for (int j = 0; j < 4; ++j)
        for (int i = i_lo; i < i_lo + 4; ++i) sum += fluid.pressure()[fluid.grid().index(i, j, k)];
    return sum / 64;
  };
  for (double t : {2e-3, 5e-3}) {
    while (fluid.time() < t - 1e-12) fluid.step(t - fluid.time());
    for (int b = 0; b < 2; ++b) {
      const double p_ode =
          ode_pressure(t, gas_mass[b], at_start / gas_mass[b], RT, v_gas, a, n, r_grain);
      EXPECT_NEAR(box_pressure(5 * b), p_ode, 2e-3 * p_ode) << "box " << b << ", t = " << t;
      EXPECT_NEAR(fluid.region_mass_added()[b], p_ode * v_gas / RT - at_start,
                  3e-3 * p_ode * v_gas / RT)
          << "box " << b << ", t = " << t;
    }
    EXPECT_GT(box_pressure(0), 1.5 * box_pressure(5)) << "t = " << t;
  }
}

TEST(ChargeBurn, VieilleRefusesAChargeThatCannotFillItsRegion) {
  const Box box;
  auto fluid = box.solver();
  Explosive bp;
  ChargeState s = charge_state(bp, 1e-6, 1.0, box.v_gas);  // 0.43 mg of gas in half a litre
  ChargeModelParams p{0, 0.6e-3, 0.01, 0.5, 2300};
  EXPECT_THROW(charge_models().make("vieille", p)->start(s, bp.gamma, box.v_gas, *fluid), Error);
  p.burn_rate = 0;
  EXPECT_THROW(charge_models().make("vieille", p), Error);
}

}  // namespace
