// Coupling verification with the real fluid solver and DEM: still water, momentum balance of a
// moving case, and the settling block.
#include <fmt/format.h>

#include <cmath>
#include <iterator>

#include "solver_setup.hpp"
#include "uwblast/cfddem/driver.hpp"
#include "uwblast/cfddem/views.hpp"
#include "uwblast/core/log.hpp"
#include "verification_cases.hpp"

namespace uwb::cfddem {

using validation::Check;

namespace {
const double kBlockVolume = 1e-6;

// Terminal slip speed of the force balance (rho_p - rho) V g = beta(w) w, by bisection.
double terminal_speed(const coupling::DragLaw& law, double eps) {
  const double d = std::cbrt(6 * kBlockVolume / M_PI);
  const double weight = (kRhoBlock - kRhoWater) * kBlockVolume * kGravity;
  double lo = 0, hi = 10;
  for (int i = 0; i < 200; ++i) {
    const double w = 0.5 * (lo + hi);
    const double f = law.beta({d, kBlockVolume, kRhoWater, kMuWater, eps, {0, 0, w}}) * w;
    (f > weight ? hi : lo) = w;
  }
  return 0.5 * (lo + hi);
}
}  // namespace

// A 3 x 3 x 3 stack of blocks held at rest in a tank of still water: after some fluid steps
// with the blocks' fluid fraction, the net fluid force on each block is its buoyancy.
std::vector<Check> still_water_checks() {
  std::vector<Check> out;
  for (const char* name : {"full", "paper"}) {
    TankSpec t;
    t.size = {0.1, 0.1, 0.2};
    auto o = coupling::options_for(name);
    auto fl = make_tank_fluid(t, o.kernel.eps_min);
    coupling::Coupler c(fl->grid(), fl->solid(), o);
    std::vector<Vec3> x, zero(27);
    for (int k = 0; k < 3; ++k)
      for (int j = 0; j < 3; ++j)
        for (int i = 0; i < 3; ++i)
          x.push_back({0.04 + 0.01 * i, 0.04 + 0.01 * j, 0.045 + 0.01 * k});
    std::vector<double> vol(27, kBlockVolume), d(27, std::cbrt(6e-6 / M_PI)), m(27, 2.1e-3);
    const coupling::ParticleView p{x, zero, zero, vol, d, m};
    FlowView flow;
    double worst = 0;
    for (int n = 0; n < 20; ++n) {
      c.update_fraction(p, n ? 1e-4 : 0.0);
      put_fraction(c, *fl);
      c.exchange(p, flow.view(*fl), 1e-4);
      if (n == 19)
        for (std::size_t b = 0; b < 27; ++b)
          worst =
              std::max(worst, norm(c.force(b) - Vec3{0, 0, kRhoWater * kGravity * kBlockVolume}) /
                                  (kRhoWater * kGravity * kBlockVolume));
      put_sources(c, *fl);
      fl->step(1e-4);
    }
    out.push_back(
        Check::abs(fmt::format("coupling.pressure_gradient.solver_still_water_{}_rel_error", name),
                   worst, 0, 0.01, "-"));
  }
  return out;
}

// 27 blocks falling through water with every force (full preset + added mass): each exchange's
// force on the blocks equals minus the force on the fluid.
std::vector<Check> momentum_balance_solver_checks() {
  TankSpec t;
  t.size = {0.1, 0.1, 0.2};
  CoupledOptions o;
  o.coupling = coupling::options_for("full");
  o.coupling.forces.added_mass = true;  // every force of the library
  o.dem_steps_per_fluid_step = 10;
  auto fl = make_tank_fluid(t, o.coupling.kernel.eps_min);
  auto dm = make_tank_dem(t);
  for (int k = 0; k < 3; ++k)
    for (int j = 0; j < 3; ++j)
      for (int i = 0; i < 3; ++i)
        dm->add_clump(0, {0.035 + 0.015 * i, 0.035 + 0.015 * j, 0.12 + 0.015 * k}, {}, {},
                      {0, 0, 20.0 * i});
  CoupledDriver drv(*dm, *fl, o);
  double worst = 0, moved = 0;
  drv.on_step([&](const CoupledDriver& d) {
    const auto& T = d.totals();
    if (T.magnitude > 0) worst = std::max(worst, norm(T.exchanged + T.on_fluid) / T.magnitude);
  });
  drv.advance_to(0.05);
  for (const Vec3& v : dm->velocity()) moved = std::max(moved, norm(v));
  return {Check::abs("coupling.momentum_balance.solver_rel_imbalance", worst, 0, 1e-10, "-"),
          Check::abs("coupling.momentum_balance.solver_max_block_speed", moved, 0.5, 0.45, "m/s")};
}

namespace {
struct Settled {
  double block_speed = 0, slip_speed = 0, eps = 0, wall_s = 0, coupling_s_per_step = 0;
};
Settled settle(const std::string& preset, double cell) {
  TankSpec t;
  t.size = {0.1, 0.1, 0.5};
  t.cell = cell;
  CoupledOptions o;
  o.coupling = coupling::options_for(preset);
  o.dem_steps_per_fluid_step = 10;
  auto fl = make_tank_fluid(t, o.coupling.kernel.eps_min);
  auto dm = make_tank_dem(t);
  dm->add_clump(0, {0.05, 0.05, 0.44});
  CoupledDriver drv(*dm, *fl, o);
  Settled s;
  int n = 0;
  drv.on_step([&](const CoupledDriver& d) {
    if (d.time() < 0.45) return;
    s.block_speed += -dm->velocity()[0].z;
    s.slip_speed += d.coupler().forces().slip[0].z;
    s.eps += d.coupler().forces().eps[0];
    ++n;
  });
  drv.advance_to(0.6);
  s.block_speed /= n, s.slip_speed /= n, s.eps /= n;
  s.coupling_s_per_step = drv.timings().coupling_s / drv.fluid_steps();
  return s;
}
}  // namespace

// One block released from rest in still water (fluid solver + DEM, `full` + added mass): its
// speed follows (m + C_a rho V) dv/dt = (m - rho V) g - beta(v) v, the drag law of `full` with
// the fluid fraction the block sees, integrated here by RK4. Checked while the added mass
// dominates (the drag under 3 % of the weight up to 20 ms); at 50 ms logged, with the run
// without the added mass (which runs 24 % ahead at first).
std::vector<Check> added_mass_checks() {
  const double times[] = {0.005, 0.01, 0.02, 0.05};
  auto run = [&](bool added_mass, double& eps_seen) {
    TankSpec t;
    t.size = {0.1, 0.1, 0.3};
    CoupledOptions o;
    o.coupling = coupling::options_for("full");
    o.coupling.forces.added_mass = added_mass;
    o.dem_steps_per_fluid_step = 10;
    auto fl = make_tank_fluid(t, o.coupling.kernel.eps_min);
    auto dm = make_tank_dem(t);
    dm->add_clump(0, {0.05, 0.05, 0.25});
    CoupledDriver drv(*dm, *fl, o);
    std::vector<double> v;
    double eps = 0;
    int n = 0;
    drv.on_step([&](const CoupledDriver& d) { eps += d.coupler().forces().eps[0], ++n; });
    for (double tc : times) drv.advance_to(tc), v.push_back(-dm->velocity()[0].z);
    eps_seen = eps / n;
    return v;
  };
  double eps = 0, eps_off = 0;
  const std::vector<double> with = run(true, eps), without = run(false, eps_off);
  const auto law = coupling::drag_laws().make(coupling::options_for("full").forces.drag);
  const double d = std::cbrt(6 * kBlockVolume / M_PI), m = kRhoBlock * kBlockVolume;
  const double m_eff = m + 0.5 * kRhoWater * kBlockVolume;
  auto accel = [&](double v) {
    const double beta = law->beta({d, kBlockVolume, kRhoWater, kMuWater, eps, {0, 0, v}});
    return ((kRhoBlock - kRhoWater) * kBlockVolume * kGravity - beta * v) / m_eff;
  };
  std::vector<Check> out;
  double v = 0, t = 0;
  const double h = 1e-5;
  for (std::size_t i = 0; i < std::size(times); ++i) {
    for (; t < times[i] - 0.5 * h; t += h) {
      const double k1 = accel(v), k2 = accel(v + 0.5 * h * k1), k3 = accel(v + 0.5 * h * k2),
                   k4 = accel(v + h * k3);
      v += h / 6 * (k1 + 2 * k2 + 2 * k3 + k4);
    }
    if (times[i] <= 0.02)
      out.push_back(Check::rel(fmt::format("coupling.added_mass.speed_at_{:.0f}ms", 1e3 * times[i]),
                               with[i], v, 0.03, "m/s"));
    log::info(
        "coupling.added_mass: t = {:.0f} ms: block speed {:.4f} m/s with added mass, "
        "{:.4f} without; equation of motion with m_eff {:.4f}",
        1e3 * times[i], with[i], without[i], v);
  }
  return out;
}

// One block released in still water: its slip reaches the terminal speed of the force balance
// with the drag law in use; the block's own speed at two grid sizes agrees.
std::vector<Check> settling_checks() {
  std::vector<Check> out;
  for (const char* preset : {"paper", "full"}) {
    const auto law = coupling::drag_laws().make(coupling::options_for(preset).forces.drag);
    const Settled fine = settle(preset, 0.01), coarse = settle(preset, 0.02);
    const double vt = terminal_speed(*law, fine.eps);
    const std::string p = std::string("coupling.settling.") + preset;
    out.push_back(Check::rel(p + ".slip_h10mm", fine.slip_speed, vt, 0.03, "m/s"));
    out.push_back(Check::rel(p + ".block_speed_h10mm", fine.block_speed, vt, 0.03, "m/s"));
    out.push_back(Check::rel(p + ".block_speed_h20mm_vs_h10mm", coarse.block_speed,
                             fine.block_speed, 0.05, "m/s"));
  }
  return out;
}

}  // namespace uwb::cfddem
