// coupling.fluidization: a bed of free spheres (DEM) in a column with water forced up through
// it. The fluid solver has no inflow boundary, so the column flow is prescribed by the 1D
// balances of form A: superficial velocity U uniform, interstitial u = U / eps per cell, and
// the pressure from eps dp/dz = <f_z> - eps rho g per layer (f the blocks' force on the fluid,
// from the coupler's S - K u). The blocks feel drag and -V grad p, so the bed lifts off when
// the pressure drop carries its buoyant weight: Ergun's minimum fluidization velocity.
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <random>

#include "coupled/prescribed.hpp"
#include "coupled/verification.hpp"
#include "uwblast/core/log.hpp"
#include "uwblast/coupling/coupler.hpp"
#include "uwblast/dem/fill.hpp"
#include "uwblast/dem/system.hpp"

namespace uwb::scenario::coupled {

using validation::Check;

namespace {
const double kRho = 998, kMu = 1e-3, kRhoP = 2100, kD = 0.01, kG = 9.81;

double ergun_umf(double eps) {
  // 150 mu (1-e)^2 U/(e^3 d^2) + 1.75 rho (1-e) U^2/(e^3 d) = (1-e)(rho_p - rho) g
  const double a = 1.75 * kRho * (1 - eps) / (eps * eps * eps * kD);
  const double b = 150 * kMu * (1 - eps) * (1 - eps) / (eps * eps * eps * kD * kD);
  const double c = -(1 - eps) * (kRhoP - kRho) * kG;
  return (-b + std::sqrt(b * b - 4 * a * c)) / (2 * a);
}

struct Column {
  fluid::Grid grid;
  PrescribedFlow flow;
  coupling::Coupler coupler;
  std::vector<double> volume, diameter;
  Column(fluid::Grid g, coupling::CouplingOptions o)
      : grid(std::move(g)), flow(grid, kRho, kMu), coupler(grid, {}, o) {}

  // Exchange at superficial velocity U; the pressure follows from the blocks' force on the fluid.
  void exchange(const dem::System& s, double U, double dt, bool first) {
    if (volume.size() != s.num_clumps()) volume = s.volume(), diameter = s.equivalent_diameter();
    const coupling::ParticleView p{s.position(), s.velocity(), s.angular_velocity(),
                                   volume,       diameter,     s.mass()};
    coupler.update_fraction(p, first ? 0.0 : dt);
    flow.each_cell([&](std::size_t c, const Vec3&) { flow.uz[c] = U / coupler.eps()[c]; });
    for (int pass = 0; pass < 2; ++pass) {  // drag does not depend on p: two passes are exact
      coupler.exchange(p, flow.view(), dt);
      double p_top = 0;
      for (int k = grid.nz() - 1; k >= 0; --k) {
        double fz = 0, ev = 0;
        for (int j = 0; j < grid.ny(); ++j)
          for (int i = 0; i < grid.nx(); ++i) {
            const std::size_t c = grid.index(i, j, k);
            fz += (coupler.sz()[c] - coupler.drag_k()[c] * flow.uz[c]) * grid.volume(i, j, k);
            ev += coupler.eps()[c] * grid.volume(i, j, k);
          }
        const double dpdz = fz / ev - kRho * kG;
        const double h = grid.width(2, k);
        const double pc = p_top - 0.5 * h * dpdz;  // cell centre, integrating down from the face
        for (int j = 0; j < grid.ny(); ++j)
          for (int i = 0; i < grid.nx(); ++i) flow.p[grid.index(i, j, k)] = pc;
        p_top -= h * dpdz;
      }
    }
  }
};
}  // namespace

std::vector<Check> fluidization_checks() {
  const double W = 0.06, H = 0.4, cell = 0.01;
  dem::Params dp;
  dp.dt = 5e-5;
  dp.bounds_lo = {-0.01, -0.01, -0.01}, dp.bounds_hi = {W + 0.01, W + 0.01, H + 0.5};
  dem::System s(dp);
  dem::Material m;
  m.youngs_modulus = 1e7;  // soft spheres: U_mf does not depend on the contact stiffness
  s.add_material(m);
  s.add_template(dem::Template::sphere("sphere", 0.5 * kD, kRhoP));
  s.add_wall(dem::Wall::box("column", {0, 0, 0}, {W, W, H + 0.4}, true));
  // A random loose pour (the DEM's random fill), 480 spheres: about 20 layers once settled.
  dem::RandomFill rf;
  rf.count = 480, rf.lo = {0.0051, 0.0051, 0.0051}, rf.hi = {W - 0.0051, W - 0.0051, H - 0.0051};
  rf.min_gap = 0.0002, rf.seed = 3;
  const int n = static_cast<int>(dem::random_fill(s, rf).size());
  coupling::CouplingOptions o = coupling::options_for("full");
  o.forces.lift = "none", o.forces.torque = "none", o.forces.added_mass = false;
  o.kernel.eps_min = 0.2;
  Column col(fluid::Grid::uniform({0, 0, 0}, {W, W, H}, {6, 6, static_cast<int>(H / cell)}), o);
  const int N = 10;
  const double dt_c = N * dp.dt;
  bool first = true;
  auto run = [&](double U, double duration, auto&& each) {
    const long long steps = std::llround(duration / dt_c);
    for (long long q = 0; q < steps; ++q) {
      col.exchange(s, U, dt_c, first);
      first = false;
      for (std::size_t b = 0; b < s.num_clumps(); ++b) s.external_force()[b] = col.coupler.force(b);
      s.advance(N);
      each();
    }
  };
  auto bed_height = [&] {  // mean centre height of the top 25 spheres
    std::vector<double> z;
    for (const Vec3& x : s.position()) z.push_back(x.z);
    std::sort(z.begin(), z.end());
    double sum = 0;
    for (std::size_t i = z.size() - 25; i < z.size(); ++i) sum += z[i];
    return sum / 25;
  };
  run(0.0, 1.0, [] {});  // settle in still water
  const double h0 = bed_height() + 0.5 * kD;
  const double eps_bed = 1 - n * (M_PI / 6 * kD * kD * kD) / (W * W * h0);
  const double umf = ergun_umf(eps_bed);
  // The fluid force on the bed includes the buoyancy (-V grad p with the hydrostatic part), so
  // the bed is carried when it reaches the full weight.
  double weight = 0;
  for (std::size_t b = 0; b < s.num_clumps(); ++b) weight += s.mass()[b] * kG;
  // Slow ramp of U from 0.5 to 1.5 U_mf. U_mf as measured in a rig: the pressure drop (here the
  // total fluid force on the bed) carries the bed's weight; and the lift-off itself,
  // the bed top risen by a quarter diameter.
  const double ramp_time = 6.0, u0 = 0.5 * umf, u1 = 1.5 * umf;
  double t = 0, u_force = 0, u_rise = 0;
  const long long steps = std::llround(ramp_time / dt_c);
  for (long long q = 0; q < steps && u_rise == 0; ++q) {
    const double U = u0 + (u1 - u0) * t / ramp_time;
    run(U, dt_c, [&] {
      if (u_force == 0 && col.coupler.totals().on_blocks.z >= weight) u_force = U;
      if (bed_height() + 0.5 * kD > h0 + 0.25 * kD) u_rise = U;
    });
    t += dt_c;
  }
  // The poured bed is looser than the Ergun case's lattice (about 0.49 in this 6 d column, wall
  // dominated); U_mf is Ergun's at the porosity the pour gives (logged).
  log::info("coupling.fluidization: bed porosity {:.3f}, Ergun U_mf {:.4f} m/s", eps_bed, umf);
  return {Check::rel("coupling.fluidization.umf_from_pressure_drop", u_force, umf, 0.15, "m/s"),
          Check::rel("coupling.fluidization.lift_off_velocity", u_rise, umf, 0.15, "m/s")};
}

}  // namespace uwb::scenario::coupled
