// DEM verification, part 1: binary impacts against Hertz theory and the restitution law,
// Coulomb friction on an incline, rolling friction; and the registration of all cases.
#include "uwblast/dem/verification.hpp"

#include <fmt/format.h>
#include <cmath>

#include "verification_cases.hpp"

namespace uwb::dem {
namespace verify {

using validation::Check;

System bench_system(Params p, Interaction in) {
  System s(p);
  s.add_material({"concrete", 2.12e10, 0.25});
  s.set_interaction(0, 0, in);
  return s;
}

namespace {

constexpr double kRadius = 2.5e-3, kBallDensity = 2100;

struct Impact {
  double duration = 0, peak_overlap = 0, rebound = 0;
};

/// Head-on impact at relative speed v: two equal spheres, or one sphere on a plane.
Impact impact(bool wall, double v, double e, double dt) {
  Params p;
  p.gravity = {};
  p.dt = dt;
  System s = bench_system(p, {e, 0.0, 0.0});
  const int t = s.add_template(Template::sphere("ball", kRadius, kBallDensity));
  const double gap = 1e-6;
  int a = -1, b;
  if (wall) {
    s.add_wall(Wall::plane("wall", {}, {1, 0, 0}));
    b = s.add_clump(t, {kRadius + gap, 0, 0}, {}, {-v, 0, 0});
  } else {
    a = s.add_clump(t, {-kRadius - gap / 2, 0, 0}, {}, {v / 2, 0, 0});
    b = s.add_clump(t, {kRadius + gap / 2, 0, 0}, {}, {-v / 2, 0, 0});
  }
  Impact r;
  bool touched = false;
  long long in_contact = 0;
  for (long long n = 0; n < 10000000; ++n) {
    s.step();
    const double xa = a >= 0 ? s.sphere_position()[0].x : 0.0;
    const double xb = s.sphere_position()[wall ? 0 : 1].x;
    const double overlap = (a >= 0 ? 2 * kRadius : kRadius) - (xb - xa);
    if (overlap > 0) {
      touched = true;
      ++in_contact;
      r.peak_overlap = std::max(r.peak_overlap, overlap);
    } else if (touched) {
      break;
    }
  }
  r.duration = in_contact * dt;
  const double va = a >= 0 ? s.velocity()[a].x : 0.0;
  r.rebound = (s.velocity()[b].x - va) / v;
  return r;
}

/// Hertz theory of a head-on elastic impact: peak overlap and duration.
void hertz_theory(bool wall, double v, double& peak, double& duration) {
  const double m = kBallDensity * 4.0 / 3.0 * M_PI * std::pow(kRadius, 3);
  const double mstar = wall ? m : m / 2, rstar = wall ? kRadius : kRadius / 2;
  const double estar = 1 / (2 * (1 - 0.25 * 0.25) / 2.12e10);
  peak = std::pow(15 * mstar * v * v / (16 * estar * std::sqrt(rstar)), 0.4);
  // t = 2 (peak / v) int_0^1 (1 - x^5/2)^-1/2 dx, the integral = Gamma(2/5) Gamma(1/2) / (5/2
  // Gamma(9/10))
  const double integral = std::tgamma(0.4) * std::sqrt(M_PI) / (2.5 * std::tgamma(0.9));
  duration = 2 * peak / v * integral;
}

}  // namespace

std::vector<Check> hertz_impact() {
  std::vector<Check> out;
  for (bool wall : {false, true})
    for (double v : {0.1, 1.0, 10.0}) {
      double peak, dur;
      hertz_theory(wall, v, peak, dur);
      const Impact r = impact(wall, v, 1.0, dur / 100);
      const std::string name =
          fmt::format("dem.hertz_impact.{}.v{:g}", wall ? "sphere_wall" : "sphere_sphere", v);
      out.push_back(Check::rel(name + ".duration", r.duration * 1e6, dur * 1e6, 0.02, "us"));
      out.push_back(
          Check::rel(name + ".peak_overlap", r.peak_overlap * 1e6, peak * 1e6, 0.02, "um"));
    }
  return out;
}

std::vector<Check> restitution() {
  std::vector<Check> out;
  for (bool wall : {false, true})
    for (double e : {0.12, 0.5, 0.9})
      for (double v : {0.1, 1.0, 10.0}) {
        double peak, dur;
        hertz_theory(wall, v, peak, dur);
        const Impact r = impact(wall, v, e, dur / 100);
        out.push_back(Check::rel(fmt::format("dem.restitution.{}.e{:g}_v{:g}",
                                             wall ? "sphere_wall" : "sphere_sphere", e, v),
                                 r.rebound, e, 0.03, "-"));
      }
  return out;
}

std::vector<Check> friction_incline() {
  std::vector<Check> out;
  const double mu = 0.5, g = 9.81;
  for (double ratio : {0.9, 1.1}) {
    const double th = std::atan(ratio * mu);
    Params p;
    p.gravity = {g * std::sin(th), 0, -g * std::cos(th)};  // the plane z = 0 tilted by th
    p.dt = 1e-6;
    System s = bench_system(p, {0.12, mu, 0.01});
    s.add_wall(Wall::plane("incline", {}, {0, 0, 1}));
    const int t = s.add_template(Template::cube_block("block", 0.01, 2100, 2.5e-3, 2.5e-3));
    s.add_clump(t, {0, 0, 5e-3});
    if (ratio < 1) {
      s.advance(200000);  // 0.2 s
      out.push_back(Check::abs("dem.friction_incline.stick_creep",
                               std::abs(s.position()[0].x) * 1e3, 0.0, 0.1, "mm"));
    } else {
      s.advance(20000);  // past the start-up transient
      const double t1 = s.time(), v1 = s.velocity()[0].x;
      s.advance(80000);
      const double a = (s.velocity()[0].x - v1) / (s.time() - t1);
      out.push_back(Check::rel("dem.friction_incline.slide_acceleration", a,
                               g * (std::sin(th) - mu * std::cos(th)), 0.03, "m/s^2"));
    }
  }
  return out;
}

std::vector<Check> rolling_friction() {
  // A soft 10 mm ball (large steps), rolling without slip at v0 on a plane.
  const double radius = 5e-3, v0 = 0.1, mur = 0.01, g = 9.81;
  Params p;
  p.gravity = {0, 0, -g};
  System s(p);
  s.add_material({"rubber", 1e8, 0.25});
  s.set_interaction(0, 0, {0.5, 0.5, mur});
  s.add_wall(Wall::plane("floor", {}, {0, 0, 1}));
  const int t = s.add_template(Template::sphere("ball", radius, 2100));
  s.add_clump(t, {0, 0, radius});
  s.advance(static_cast<long long>(0.05 / s.dt()));  // come to rest on the floor
  s.set_velocity(0, {v0, 0, 0}, {0, v0 / radius, 0});
  const double x0 = s.position()[0].x;
  const long long max_steps = static_cast<long long>(10.0 / s.dt());
  for (long long n = 0; n < max_steps && s.velocity()[0].x > 0; ++n) s.step();
  const double d = s.position()[0].x - x0;
  return {Check::rel("dem.rolling_friction.stop_distance", d * 1e3,
                     v0 * v0 / (2 * (5.0 / 7.0) * mur * g) * 1e3, 0.05, "mm")};
}

}  // namespace verify

void register_validation(validation::Registry& reg) {
  using namespace verify;
  reg.add({"dem.hertz_impact",
           "elastic sphere-sphere / sphere-wall impacts: duration, peak overlap vs Hertz", true,
           hertz_impact});
  reg.add({"dem.restitution", "rebound ratio vs the restitution coefficient e = 0.12, 0.5, 0.9",
           true, restitution});
  reg.add({"dem.friction_incline",
           "8-sphere block on an incline: sticks at 0.9 mu, slides at g(sin - mu cos)", true,
           friction_incline});
  reg.add({"dem.rolling_friction", "rolling ball stops at v0^2 / (2 (5/7) mu_r g)", true,
           rolling_friction});
  reg.add({"dem.free_rotation", "torque-free asymmetric clump keeps energy and angular momentum",
           true, free_rotation});
  reg.add({"dem.elastic_gas", "frictionless elastic spheres in a closed box conserve energy", true,
           elastic_gas});
  reg.add({"dem.block_restitution",
           "rounded-box cube flat on a plane / a cube: rebound ratio e = 0.12, 0.5, 0.9, no spin "
           "(hertz and hertz_clipped)",
           true, block_restitution});
  reg.add({"dem.block_tip", "cube dropped on an edge / a corner tips and comes to rest flat", true,
           block_tip});
  reg.add({"dem.block_roll_over",
           "cube turned over its edge lands on its next face with a rigid cube's spin ratio, "
           "rests there",
           true, block_roll_over});
  reg.add({"dem.block_incline",
           "cube on an incline: sticks at 0.9 mu, slides at g(sin - mu cos) without turning", true,
           block_incline});
  reg.add({"dem.block_column", "a column of 5 cubes face on face stays at rest for 0.1 s", true,
           block_column});
  // Not in --fast: a known failure (drift 5e-3, docs/theory.md: the face contact's weights
  // follow the overlap area without the lateral force that would make them conservative).
  reg.add({"dem.block_gas", "frictionless elastic spinning cubes in a closed box conserve energy",
           false, block_gas});
  reg.add({"dem.block_weight",
           "resting cubes: normal force = the weight above, shared by the 4 corner points", true,
           block_weight});
  reg.add({"dem.stack_at_rest", "the 1331-block stack in the closed cavity stays at rest", false,
           stack_at_rest});
}

}  // namespace uwb::dem
