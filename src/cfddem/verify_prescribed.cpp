// Coupling verification with prescribed flows: fluid fraction, pressure-gradient force,
// momentum balance and the Ergun pressure drop of a fixed bed.
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <random>

#include "prescribed.hpp"
#include "uwblast/core/log.hpp"
#include "uwblast/coupling/coupler.hpp"
#include "verification_cases.hpp"

namespace uwb::cfddem {

using validation::Check;

std::vector<Check> fluid_fraction_checks() {
  std::vector<Check> out;
  const auto g = study_grid_near_bench();
  coupling::CouplingOptions o = coupling::options_for("full");
  {  // The intact stack on the study's graded grid.
    const BlockSet b = study_stack();
    coupling::Coupler c(g, {}, o);
    c.update_fraction(b.view(), 0);
    double on_grid = 0, blocks = 0, lo = 1, hi = 0;
    for (double v : c.solid_volume()) on_grid += v;
    for (double v : b.volume) blocks += v;
    for (double e : c.eps()) lo = std::min(lo, e), hi = std::max(hi, e);
    out.push_back(Check::abs("coupling.fluid_fraction.stack_volume_error",
                             std::abs(on_grid - blocks) / blocks, 0, 1e-12, "-"));
    out.push_back(
        Check::abs("coupling.fluid_fraction.stack_eps_min", lo, o.kernel.eps_min, 0, "-"));
    out.push_back(Check::abs("coupling.fluid_fraction.stack_eps_max", hi, 1.0, 0, "-"));
  }
  {  // One block moving diagonally through the 10 mm zone into the 20 mm cells at 1 m/s.
    BlockSet b;
    b.add({0.63, 0.23, 0.03}, 1e-6, 2100, {1, 0.5, 0.5});
    coupling::Coupler c(g, {}, o);
    const double dt = 2e-4;
    const double h = 0.5 * o.kernel.width * b.d[0];
    double ratio_step = 0, ratio_rate = 0, max_neighbour = 0, total_err = 0;
    double lo = 1;
    std::vector<double> prev;
    for (int n = 0; n <= 1000; ++n) {
      b.x[0] = Vec3{0.63, 0.23, 0.03} + n * dt * b.v[0];
      c.update_fraction(b.view(), n ? dt : 0.0);
      double sum = 0;
      for (double v : c.solid_volume()) sum += v;
      total_err = std::max(total_err, std::abs(sum - 1e-6) / 1e-6);
      for (int k = 0; k < g.nz(); ++k)
        for (int j = 0; j < g.ny(); ++j)
          for (int i = 0; i < g.nx(); ++i) {
            const std::size_t cell = g.index(i, j, k);
            const double vc = g.volume(i, j, k), e = c.eps()[cell];
            lo = std::min(lo, e);
            // Step-to-step: |d eps| <= (V / V_cell) |dx|_max / h per axis of motion (the 1D
            // kernel density is at most 1/h), summed over the three axes the block moves along.
            const double dx = dt * (std::abs(b.v[0].x) + std::abs(b.v[0].y) + std::abs(b.v[0].z));
            const double bound = 1e-6 / vc * dx / h;
            if (!prev.empty()) ratio_step = std::max(ratio_step, std::abs(e - prev[cell]) / bound);
            if (n) ratio_rate = std::max(ratio_rate, std::abs(c.deps_dt()[cell]) * dt / bound);
            // Cell to cell, in the uniform 10 mm zone: |W_i - W_i+1| <= pi dx^2 / (2 h^2).
            if (i + 1 < g.nx() && std::abs(g.width(0, i) - 0.01) < 1e-9 &&
                std::abs(g.width(0, i + 1) - 0.01) < 1e-9 &&
                std::abs(g.width(1, j) - 0.01) < 1e-9 && std::abs(g.width(2, k) - 0.01) < 1e-9) {
              const double jump = std::abs(e - c.eps()[g.index(i + 1, j, k)]);
              const double nb_bound = 1e-6 / vc * M_PI * 1e-4 / (2 * h * h);
              max_neighbour = std::max(max_neighbour, jump / nb_bound);
            }
          }
      prev.assign(c.eps().begin(), c.eps().end());
    }
    out.push_back(
        Check::abs("coupling.fluid_fraction.moving_volume_error", total_err, 0, 1e-12, "-"));
    out.push_back(Check::abs("coupling.fluid_fraction.moving_eps_min", lo, 0.7, 0.3, "-"));
    // Ratios to the analytic bounds: pass when <= 1 (reference 0.5, tolerance 0.5).
    out.push_back(
        Check::abs("coupling.fluid_fraction.step_change_over_bound", ratio_step, 0.5, 0.5, "-"));
    out.push_back(Check::abs("coupling.fluid_fraction.rate_over_bound", ratio_rate, 0.5, 0.5, "-"));
    out.push_back(
        Check::abs("coupling.fluid_fraction.cell_jump_over_bound", max_neighbour, 0.5, 0.5, "-"));
  }
  return out;
}

std::vector<Check> pressure_gradient_prescribed_checks() {
  std::vector<Check> out;
  const auto g = study_grid_near_bench();
  const BlockSet b = study_stack();
  PrescribedFlow f(g);
  const Vec3 gp{3.0e5, -1.2e5, 8.0e5};  // a blast-like gradient, Pa/m
  f.set_pressure([&](const Vec3& x) { return 2e5 + dot(gp, x); });
  coupling::Coupler c(g, {}, coupling::options_for("full"));
  c.update_fraction(b.view(), 0);
  c.exchange(b.view(), f.view(), 5e-5);
  double err = 0;
  for (std::size_t p = 0; p < b.size(); ++p)
    err = std::max(err, norm(c.forces().pressure[p] + b.volume[p] * gp) / (b.volume[p] * norm(gp)));
  out.push_back(Check::abs("coupling.pressure_gradient.uniform_max_rel_error", err, 0, 0.01, "-"));
  // Still, hydrostatic water: net force = buoyancy (both presets: -V grad p and Eq. 4).
  f.set_pressure([&](const Vec3& x) { return 1.01325e5 + 998 * 9.81 * (0.4 - x.z); });
  for (const char* name : {"full", "paper"}) {
    coupling::Coupler s(g, {}, coupling::options_for(name));
    s.update_fraction(b.view(), 0);
    s.exchange(b.view(), f.view(), 5e-5);
    double worst = 0;
    for (std::size_t p = 0; p < b.size(); ++p)
      worst = std::max(worst, std::abs(s.force(p).z / (998 * 9.81 * b.volume[p]) - 1));
    out.push_back(
        Check::abs(std::string("coupling.pressure_gradient.still_water_") + name + "_rel_error",
                   worst, 0, 0.01, "-"));
  }
  return out;
}

std::vector<Check> momentum_balance_prescribed_checks() {
  const auto g = study_grid_near_bench();
  BlockSet b = study_stack();
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> s(-1, 1);
  for (std::size_t p = 0; p < b.size(); ++p)
    b.v[p] = {3 * s(rng), s(rng), 2 * s(rng)}, b.w[p] = {50 * s(rng), 50 * s(rng), 50 * s(rng)};
  coupling::CouplingOptions o = coupling::options_for("full");
  o.pressure_reaction = true;  // every force through S and K
  o.forces.added_mass = true;
  coupling::Coupler c(g, {}, o);
  PrescribedFlow f(g);
  double worst = 0;
  const double dt = 5e-5;
  for (int n = 0; n < 20; ++n) {
    const double t = n * dt;
    f.set_velocity([&](const Vec3& x) {
      return Vec3{5 * std::sin(40 * x.z + 100 * t), 2 * std::cos(30 * x.x),
                  4 * std::sin(25 * x.y - 50 * t)};
    });
    f.set_pressure([&](const Vec3& x) {
      return 1e5 + 1e6 * std::exp(-50 * norm2(x - Vec3{0.7, 0.3, 0.06}));
    });
    c.update_fraction(b.view(), n ? dt : 0.0);
    c.exchange(b.view(), f.view(), dt);
    f.set_velocity([&](const Vec3& x) {
      return Vec3{std::cos(20 * x.y), 0.5, -std::sin(10 * x.x + t)};
    });
    c.finish(f.view());
    const auto& T = c.totals();
    worst = std::max(worst, norm(T.exchanged + T.on_fluid) / T.magnitude);
    if (n == 19) {  // angular momentum about the stack's centre (informative, logged)
      const Vec3 x0{0.695, 0.30, 0.095};
      Vec3 on_blocks, on_fluid;
      double scale = 0;
      for (std::size_t p = 0; p < b.size(); ++p) {
        on_blocks += c.torque(p) + cross(b.x[p] - x0, c.force(p));
        scale += norm(c.torque(p)) + norm(b.x[p] - x0) * norm(c.force(p));
      }
      for (int k = 0; k < g.nz(); ++k)
        for (int j = 0; j < g.ny(); ++j)
          for (int i = 0; i < g.nx(); ++i) {
            const std::size_t q = g.index(i, j, k);
            const Vec3 fq =
                Vec3{c.sx()[q], c.sy()[q], c.sz()[q]} - c.drag_k()[q] * f.view().velocity(q);
            on_fluid += cross(g.center(i, j, k) - x0, g.volume(i, j, k) * fq);
          }
      log::info(
          "coupling.momentum_balance: angular momentum of the whole exchange (all forces, about "
          "the stack centre): imbalance {:.3g} of the sum of |moments| (the linear forces' "
          "reactions act over the stencils)",
          norm(on_blocks + on_fluid) / scale);
    }
    for (std::size_t p = 0; p < b.size(); ++p) b.x[p] += dt * b.v[p];
  }
  // Angular momentum of the torque's reaction: with the torque alone, the moment of S about
  // the origin is minus the sum of the torques on the blocks (the couple has no net force).
  coupling::CouplingOptions ot = o;
  ot.forces.drag = "none", ot.forces.pressure = "none", ot.forces.lift = "none";
  ot.forces.added_mass = false;
  coupling::Coupler ct(g, {}, ot);
  ct.update_fraction(b.view(), 0);
  ct.exchange(b.view(), f.view(), dt);
  Vec3 moment;
  for (int k = 0; k < g.nz(); ++k)
    for (int j = 0; j < g.ny(); ++j)
      for (int i = 0; i < g.nx(); ++i) {
        const std::size_t n = g.index(i, j, k);
        moment +=
            cross(g.center(i, j, k), g.volume(i, j, k) * Vec3{ct.sx()[n], ct.sy()[n], ct.sz()[n]});
      }
  double sum_t = 0;
  for (const Vec3& q : ct.forces().torque) sum_t += norm(q);
  return {Check::abs("coupling.momentum_balance.prescribed_rel_imbalance", worst, 0, 1e-10, "-"),
          Check::abs("coupling.momentum_balance.torque_couple_rel_imbalance",
                     norm(moment + ct.totals().torque) / sum_t, 0, 1e-10, "-")};
}

// Water forced up through a fixed bed: spheres on a cubic lattice of spacing a with solid
// fraction 0.6 (porosity 0.4), superficial velocity U, interstitial u = U / eps per cell (1D
// continuity). Form A, steady: eps dp/dz = f_z - eps rho g, so the dynamic pressure drop is
// the sum over cells of -f_z / eps V / A, compared with Ergun's equation for the bed height.
std::vector<Check> ergun_checks() {
  std::vector<Check> out;
  const double d = 0.01, eps0 = 0.4, a = d * std::cbrt(M_PI / (6 * (1 - eps0)));
  // 24 layers (23 d): the kernel smooths eps over about h = 1.5 d at the bed's top and bottom,
  // where the drag (nonlinear in eps) falls short of the sharp bed; that deficit scales as h/L
  // (8 % with 12 layers, 1-3 % with 24 for the Ergun law itself, see docs/validation.md).
  const int nxy = 6, layers = 24;
  const double side = nxy * a, L = layers * a;
  const int ncell_xy = 6, ncell_z = static_cast<int>(std::lround((L + 0.1) / 0.01));
  const auto g =
      uwb::Grid::uniform({0, 0, -0.05}, {side, side, L + 0.05}, {ncell_xy, ncell_xy, ncell_z});
  BlockSet b;
  for (int k = 0; k < layers; ++k)
    for (int j = 0; j < nxy; ++j)
      for (int i = 0; i < nxy; ++i)
        b.add({(i + 0.5) * a, (j + 0.5) * a, (k + 0.5) * a}, M_PI / 6 * d * d * d, 2100);
  const double rho = 998, mu = 1e-3, A = side * side;
  for (const char* law : {"di_felice", "ergun_wen_yu"}) {
    coupling::CouplingOptions o = coupling::options_for("full");
    o.forces.drag = law;
    o.forces.lift = "none", o.forces.added_mass = false, o.forces.torque = "none";
    o.kernel.eps_min = 0.2;  // below the bed's 0.4, so the clip does not touch the bed
    coupling::Coupler c(g, {}, o);
    c.update_fraction(b.view(), 0);
    for (double U : {0.002, 0.01, 0.05}) {
      PrescribedFlow f(g, rho, mu);
      f.each_cell([&](std::size_t cell, const Vec3&) { f.uz[cell] = U / c.eps()[cell]; });
      c.exchange(b.view(), f.view(), 1e-3);
      double dp = 0;
      for (int k = 0; k < g.nz(); ++k)
        for (int j = 0; j < g.ny(); ++j)
          for (int i = 0; i < g.nx(); ++i) {
            const std::size_t cell = g.index(i, j, k);
            const double fz = c.sz()[cell] - c.drag_k()[cell] * f.uz[cell];
            dp -= fz / c.eps()[cell] * g.volume(i, j, k) / A;
          }
      const double ergun =
          L * (150 * mu * (1 - eps0) * (1 - eps0) * U / (eps0 * eps0 * eps0 * d * d) +
               1.75 * rho * (1 - eps0) * U * U / (eps0 * eps0 * eps0 * d));
      out.push_back(Check::rel(fmt::format("coupling.ergun.{}.U{}mm_s", law, U * 1e3), dp, ergun,
                               0.10, "Pa"));
    }
  }
  return out;
}

}  // namespace uwb::cfddem
