// coupling.fluidization: a bed of free spheres (DEM) in a column with water forced up through
// it. The fluid solver has no inflow boundary, so the column flow is prescribed by the 1D
// balances of form A: superficial velocity U uniform, interstitial u = U / eps per cell, and
// the pressure from eps dp/dz = <f_z> - eps rho g per layer (f the blocks' force on the fluid,
// from the coupler's S - K u). The blocks feel drag and -V grad p, so the bed lifts off when
// the pressure drop carries its buoyant weight: Ergun's minimum fluidization velocity.
//
// The rig: a square column of 6 d with smooth (frictionless) walls, as fluidization rigs are
// built (glass or perspex; with rough walls in so narrow a column the walls carry part of the
// bed's weight, Janssen). The bed is poured frictionless (it settles dense, porosity about 0.4,
// the Ergun case's), then the spheres' friction is restored. U is ramped slowly up through
// U_mf and U_mf is read off as in a rig (Kunii & Levenspiel): (1) the intersection of the
// fixed-bed pressure-drop branch with the fluidized plateau, (2) the onset of bed expansion,
// the expanded branch of the bed height H(U) extrapolated back to the packed height.
#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <memory>

#include "uwblast/core/error.hpp"
#include "uwblast/core/log.hpp"
#include "uwblast/coupling/coupler.hpp"
#include "uwblast/coupling/prescribed.hpp"
#include "uwblast/dem/fill.hpp"
#include "uwblast/dem/system.hpp"
#include "verification_cases.hpp"

namespace uwb::cfddem {

using validation::Check;

namespace {
const double kD = 0.01;

double ergun_umf(double eps) {
  // 150 mu (1-e)^2 U/(e^3 d^2) + 1.75 rho (1-e) U^2/(e^3 d) = (1-e)(rho_p - rho) g
  const double a = 1.75 * kRhoWater * (1 - eps) / (eps * eps * eps * kD);
  const double b = 150 * kMuWater * (1 - eps) * (1 - eps) / (eps * eps * eps * kD * kD);
  const double c = -(1 - eps) * (kRhoBlock - kRhoWater) * kGravity;
  return (-b + std::sqrt(b * b - 4 * a * c)) / (2 * a);
}

// Volume of a sphere (centre z0, radius r) between the planes z = a and z = b.
double sphere_slab_volume(double z0, double r, double a, double b) {
  const double lo = std::max(a, z0 - r), hi = std::min(b, z0 + r);
  if (hi <= lo) return 0;
  auto prim = [&](double z) { return r * r * (z - z0) - std::pow(z - z0, 3) / 3; };
  return M_PI * (prim(hi) - prim(lo));
}

struct Column {
  uwb::Grid grid;
  coupling::PrescribedFlow flow;
  coupling::Coupler coupler;
  std::vector<double> volume, diameter;
  double dp_dynamic = 0;  // p(bottom) - p(top) - rho g L, Pa
  Column(uwb::Grid g, coupling::CouplingOptions o)
      : grid(std::move(g)), flow(grid, kRhoWater, kMuWater), coupler(grid, {}, o) {}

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
        const double dpdz = fz / ev - kRhoWater * kGravity;
        const double h = grid.width(2, k);
        const double pc = p_top - 0.5 * h * dpdz;  // cell centre, integrating down from the face
        for (int j = 0; j < grid.ny(); ++j)
          for (int i = 0; i < grid.nx(); ++i) flow.p[grid.index(i, j, k)] = pc;
        p_top -= h * dpdz;
      }
      dp_dynamic = p_top - kRhoWater * kGravity * (grid.hi().z - grid.lo().z);
    }
  }
};

struct Sample {
  double U = 0;       // superficial velocity, m/s
  double dp = 0;      // dynamic pressure drop over the bed, Pa
  double height = 0;  // bed height 2 <z> (mean sphere centre height), m
};

// Least squares dp = a U + b U^2 (Ergun's form) over the samples.
std::pair<double, double> fit_ergun_form(const std::vector<Sample>& s) {
  double s2 = 0, s3 = 0, s4 = 0, y1 = 0, y2 = 0;
  for (const Sample& q : s) {
    const double u = q.U;
    s2 += u * u, s3 += u * u * u, s4 += u * u * u * u, y1 += q.dp * u, y2 += q.dp * u * u;
  }
  const double det = s2 * s4 - s3 * s3;
  return {(y1 * s4 - y2 * s3) / det, (s2 * y2 - s3 * y1) / det};
}

// Least squares H = c + e U.
std::pair<double, double> fit_line(const std::vector<Sample>& s) {
  double n = 0, su = 0, sh = 0, suu = 0, suh = 0;
  for (const Sample& q : s)
    n += 1, su += q.U, sh += q.height, suu += q.U * q.U, suh += q.U * q.height;
  const double e = (n * suh - su * sh) / (n * suu - su * su);
  return {(sh - e * su) / n, e};
}
}  // namespace

// The rig's column with the poured (not yet settled) bed of spheres: frictionless between the
// spheres (a dense bed), rig.wall_friction at the walls. DEM step: at most 12.7 % of the Rayleigh
// time (5e-5 s at E = 1e7 Pa), steps_per_interval of it per coupling interval dt_c.
struct PouredBed {
  std::unique_ptr<dem::System> dem;
  int sphere_material = 0, spheres = 0, steps_per_interval = 0;
  dem::Interaction rough;  // mu_s = 0.5, mu_r = 0.01 (the blocks' calibration)
};
PouredBed pour_bed(const FluidizationRig& rig, double dt_c) {
  const double W = rig.width_d * kD, H = rig.pour_height;
  PouredBed bed;
  dem::Params dp;
  bed.steps_per_interval =
      static_cast<int>(std::ceil(dt_c / (5e-5 * std::sqrt(1e7 / rig.youngs_modulus))));
  dp.dt = dt_c / bed.steps_per_interval;
  dp.bounds_lo = {-0.01, -0.01, -0.01}, dp.bounds_hi = {W + 0.01, W + 0.01, H + 0.5};
  bed.dem = std::make_unique<dem::System>(dp);
  dem::System& s = *bed.dem;
  dem::Material m;
  m.youngs_modulus = rig.youngs_modulus;
  const int sphere_mat = s.add_material(m), wall_mat = s.add_material(m);
  dem::Interaction smooth = bed.rough;
  smooth.friction = 0, smooth.rolling_friction = 0;
  s.set_interaction(sphere_mat, sphere_mat, smooth);  // poured frictionless: a dense bed
  dem::Interaction wall = bed.rough;
  wall.friction = rig.wall_friction, wall.rolling_friction = 0;
  s.set_interaction(sphere_mat, wall_mat, wall);
  s.add_template(dem::Template::sphere("sphere", 0.5 * kD, kRhoBlock, sphere_mat));
  s.add_wall(dem::Wall::box("column", {0, 0, 0}, {W, W, H + 0.4}, true, wall_mat));
  dem::RandomFill rf;
  rf.count = rig.spheres, rf.lo = {0.0051, 0.0051, 0.0051};
  rf.hi = {W - 0.0051, W - 0.0051, H - 0.0051};
  rf.min_gap = 0.0002, rf.seed = 3;
  bed.spheres = static_cast<int>(dem::random_fill(s, rf).size());
  bed.sphere_material = sphere_mat;
  return bed;
}

// U_mf as read off a rig's plots (Kunii & Levenspiel), with the branches told apart by the data:
// the fixed bed from the start of the ramp while dp < 90 % of the fluidized plateau (the mean
// dp once the bed stands a diameter above its fixed height line; first pass: 90 % of the
// buoyant weight); (1) the Ergun-form fit dp = a U + b U^2 of the fixed
// branch meets the plateau; (2) the line through the early expanded branch H(U) (0.1 .. 1 d
// above the fixed line) meets the fixed branch's line (the bed's elastic decompression).
void read_umf(const std::vector<Sample>& samples, FluidizationResult& r) {
  auto mean_dp = [](const std::vector<Sample>& v) {
    double sum = 0;
    for (const Sample& q : v) sum += q.dp;
    return sum / static_cast<double>(v.size());
  };
  std::vector<Sample> fixed, fluidized, expanding;
  for (int pass = 0; pass < 2; ++pass) {  // the plateau, then the fixed branch below it
    fixed.clear();
    const double limit = pass ? 0.9 * r.plateau_measured : 0.9 * r.plateau_dp;
    for (const Sample& q : samples) {  // from the start of the ramp up to the limit
      if (q.dp >= limit) break;
      fixed.push_back(q);
    }
    if (fixed.size() < 10)
      throw Error(fmt::format("coupling.fluidization: {} fixed-bed samples", fixed.size()));
    const auto [c, e] = fit_line(fixed);
    fluidized.clear(), expanding.clear();
    for (const Sample& q : samples) {
      const double rise = q.height - (c + e * q.U);
      if (rise > kD) fluidized.push_back(q);
      if (rise > 0.1 * kD && rise < kD) expanding.push_back(q);
    }
    if (fluidized.size() < 10 || expanding.size() < 10)
      throw Error(fmt::format(
          "coupling.fluidization: too few samples on a branch (fluidized {}, expanding {})",
          fluidized.size(), expanding.size()));
    r.plateau_measured = mean_dp(fluidized);
    if (pass == 1) {
      const auto [a, b] = fit_ergun_form(fixed);
      r.umf_pressure_drop = (-a + std::sqrt(a * a + 4 * b * r.plateau_measured)) / (2 * b);
      const auto [ce, ee] = fit_line(expanding);
      r.umf_expansion = (ce - c) / (e - ee);
    }
  }
}

// 2 <z>: the height of a uniform bed with the same mean centre height.
double bed_height(const dem::System& s) {
  double sum = 0;
  for (const Vec3& x : s.position()) sum += x.z;
  return 2 * sum / static_cast<double>(s.num_clumps());
}
// Mean centre height of the top 25 spheres.
double top25_height(const dem::System& s) {
  std::vector<double> z;
  for (const Vec3& x : s.position()) z.push_back(x.z);
  std::sort(z.begin(), z.end());
  double sum = 0;
  for (std::size_t i = z.size() - 25; i < z.size(); ++i) sum += z[i];
  return sum / 25;
}

FluidizationResult run_fluidization(const FluidizationRig& rig) {
  const double W = rig.width_d * kD, H = rig.pour_height, cell = kD;
  const double dt_c = 5e-4;  // coupling interval
  PouredBed bed = pour_bed(rig, dt_c);
  dem::System& s = *bed.dem;
  const int n = bed.spheres, N = bed.steps_per_interval, sphere_mat = bed.sphere_material;
  const dem::Interaction rough = bed.rough;
  coupling::CouplingOptions o = coupling::options_for("full");
  o.forces.lift = "none", o.forces.torque = "none", o.forces.added_mass = false;
  o.kernel.eps_min = 0.2;  // below the bed's porosity, so the clip does not touch the bed
  const std::array<int, 3> cells{rig.width_d, rig.width_d, static_cast<int>(std::lround(H / cell))};
  Column col(uwb::Grid::uniform({0, 0, 0}, {W, W, H}, cells), o);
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
  auto height = [&] { return bed_height(s); };
  auto top_height = [&] { return top25_height(s); };
  run(0.0, rig.settle_time, [] {});  // settle in still water, frictionless
  s.set_interaction(sphere_mat, sphere_mat, rough);
  run(0.0, 0.2, [] {});

  FluidizationResult r;
  r.spheres = n;
  r.height = height();
  const double vp = M_PI / 6 * kD * kD * kD;
  r.eps_mean = 1 - n * vp / (W * W * r.height);
  {  // bulk porosity: the solid fraction of the middle half of the bed, slab-exact
    const double a = 0.25 * r.height, b = 0.75 * r.height;
    double solid = 0;
    for (const Vec3& x : s.position()) solid += sphere_slab_volume(x.z, 0.5 * kD, a, b);
    r.eps_bulk = 1 - solid / (W * W * (b - a));
  }
  r.umf_ergun = ergun_umf(r.eps_bulk);
  double weight = 0;  // buoyant weight of the bed
  for (std::size_t b = 0; b < s.num_clumps(); ++b)
    weight += (s.mass()[b] - kRhoWater * vp) * kGravity;
  r.plateau_dp = weight / (W * W);

  std::vector<Sample> samples;
  const double u0 = rig.ramp_from * r.umf_ergun, u1 = rig.ramp_to * r.umf_ergun;
  const double top0 = top_height();
  const long long steps = std::llround((rig.ramp_to - rig.ramp_from) / rig.ramp_rate / dt_c);
  for (long long q = 0; q < steps; ++q) {
    const double U = u0 + (u1 - u0) * static_cast<double>(q) / static_cast<double>(steps);
    run(U, dt_c, [&] {
      // The manometer's reading: the dynamic pressure drop of the column.
      samples.push_back({U, col.dp_dynamic, height()});
      if (r.u_first_carried == 0 && samples.back().dp >= r.plateau_dp) r.u_first_carried = U;
      if (r.u_top_rise == 0 && top_height() > top0 + 0.25 * kD) r.u_top_rise = U;
    });
  }
  log::info(
      "coupling.fluidization: {} spheres, bed height {:.4f} m, porosity bulk {:.3f} / mean "
      "{:.3f}; Ergun U_mf {:.4f} m/s (at the mean porosity {:.4f}); buoyant weight / area "
      "{:.1f} Pa; U where dp first carries the bed {:.4f} m/s, where the bed top has risen d/4 "
      "{:.4f} m/s (0: not in the ramp)",
      n, r.height, r.eps_bulk, r.eps_mean, r.umf_ergun, ergun_umf(r.eps_mean), r.plateau_dp,
      r.u_first_carried, r.u_top_rise);
  read_umf(samples, r);
  log::info(
      "coupling.fluidization: plateau {:.1f} Pa; U_mf from the pressure drop {:.4f} m/s, "
      "from the bed expansion {:.4f} m/s",
      r.plateau_measured, r.umf_pressure_drop, r.umf_expansion);
  return r;
}

std::vector<Check> fluidization_checks() {
  const FluidizationResult r = run_fluidization({});
  return {Check::abs("coupling.fluidization.bulk_porosity", r.eps_bulk, 0.4, 0.03, "-"),
          Check::rel("coupling.fluidization.umf_from_pressure_drop", r.umf_pressure_drop,
                     r.umf_ergun, 0.15, "m/s"),
          Check::rel("coupling.fluidization.umf_from_bed_expansion", r.umf_expansion, r.umf_ergun,
                     0.15, "m/s"),
          Check::rel("coupling.fluidization.plateau_over_buoyant_weight", r.plateau_measured,
                     r.plateau_dp, 0.05, "Pa")};
}

}  // namespace uwb::cfddem
