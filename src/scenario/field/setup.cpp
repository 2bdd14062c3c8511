#include "uwblast/scenario/field/setup.hpp"

#include <fmt/format.h>

#include <cmath>

#include "uwblast/core/error.hpp"
#include "uwblast/core/log.hpp"
#include "uwblast/fluid/case_section.hpp"
#include "uwblast/scenario/blast/charge.hpp"
#include "uwblast/scenario/blast/grain_burn.hpp"

namespace uwb::scenario::field {

namespace {
FieldBench bench_of(const config::Table& t) {
  FieldBench b;
  const auto &g = t.sub("bench"), &h = t.sub("holes");
  b.height = g.real("height"), b.water_depth = g.real("water_depth");
  b.burden = g.real("burden"), b.broken_depth = g.real("broken_depth");
  b.row_length = g.real("row_length");
  b.front_margin = g.real("front_margin"), b.side_margin = g.real("side_margin");
  b.back_margin = g.real("back_margin"), b.air_gap = g.real("air_gap");
  b.holes = int(h.integer("count"));
  b.hole_diameter = h.real("diameter"), b.charge_mass = h.real("charge_mass");
  b.delay = h.real("delay"), b.region_radius = h.real("region_radius");
  b.explosive = &explosive(h.str("explosive"));
  if (b.burden >= b.zone_depth())
    throw Error(fmt::format("{}: key 'broken_depth' = {:g} m must exceed the burden {:g} m",
                            g.where("broken_depth"), b.zone_depth(), b.burden));
  return b;
}

RosinRammler sizes_of(const config::Table& t, const FieldBench& b, bool& kuz) {
  const auto& r = t.sub("rock");
  kuz = !(r.real("x50") > 0 && r.real("uniformity") > 0);
  if (!kuz) return {r.real("x50"), r.real("uniformity")};
  BlastDesign d;
  d.burden = b.burden, d.spacing = b.spacing(), d.bench_height = b.height;
  d.hole_diameter = b.hole_diameter, d.charge_length = b.charge_length();
  d.charge_mass = b.charge_mass, d.rock_factor = r.real("rock_factor");
  d.relative_weight_strength = b.explosive->relative_weight_strength();
  return kuz_ram(d);
}
}  // namespace

FieldSetup FieldSetup::from(const config::Table& t) {
  FieldSetup s;
  s.bench = bench_of(t);
  s.eta = t.real("holes.eta");
  s.bubble_equivalent = t.str("holes.region_energy") == "bubble";
  const auto& h = t.sub("holes");
  blast::read_grain_burn_keys(h, s.grains);
  // A detonating explosive's keys and a burning one's; a key of the other kind is a warning.
  const bool burns = !s.bench.explosive->detonates;
  for (const auto& [key, used] : {std::pair{"eta", !burns},
                                  {"region_energy", !burns},
                                  {"grain_diameter", burns},
                                  {"burn_rate", burns},
                                  {"burn_rate_exponent", burns},
                                  {"flame_temperature", burns}})
    if (!used && h.is_set(key))
      log::warn("{}: key 'holes.{}' has no effect with holes.explosive = \"{}\"", h.where(key), key,
                s.bench.explosive->name);
  s.sizes = sizes_of(t, s.bench, s.kuz_ram_sizes);
  const auto& r = t.sub("rock");
  s.x_min = r.real("x_min"), s.x_max = r.real("x_max");
  if (!(s.x_max > s.x_min))
    throw Error(fmt::format("{}: key 'x_max' = {:g} m must exceed x_min = {:g} m", r.where("x_max"),
                            s.x_max, s.x_min));
  s.seed = std::uint64_t(r.integer("seed"));
  s.joint_aperture = r.real("joint_aperture");
  if (!(s.joint_aperture < 0.2 * s.x_min))
    throw Error(fmt::format("{}: key 'joint_aperture' = {:g} m must be below x_min / 5 = {:g} m",
                            r.where("joint_aperture"), s.joint_aperture, 0.2 * s.x_min));
  s.rock = {"rock", r.real("youngs_modulus"), r.real("poisson_ratio")};
  s.rock_contact = {r.real("restitution"), r.real("friction"), 0.0};
  s.rock_density = r.real("density"), s.rounding_fraction = r.real("rounding_fraction");
  const auto& f = t.sub("fluid");
  s.fine_cell = f.real("fine_cell"), s.cell = f.real("cell");
  if (s.bench.region_radius < 1.5 * s.fine_cell * (1 - 1e-9))
    throw Error(fmt::format(
        "{}: key 'region_radius' = {:g} m: the gas region needs at least 1.5 fine cells ({:g} m)",
        t.sub("holes").where("region_radius"), s.bench.region_radius, 1.5 * s.fine_cell));
  s.fluid = fluid::fluid_params(f);
  s.settle_time = t.real("dem.settle_time");
  s.rest_speed = t.real("run.rest_speed");
  return s;
}

double region_energy_share(const FieldSetup& f, double v0, double p_h) {
  if (!f.bubble_equivalent) return f.eta;
  const FieldBench& b = f.bench;
  const double mQ = b.charge_mass * b.explosive->heat_of_explosion;
  const double v_max = f.eta * mQ / p_h;  // Rayleigh: the bubble's work against p_h
  if (!(v_max > v0))
    throw Error(fmt::format(
        "field: the gas region's pores ({:.3g} m^3) exceed the bubble of its charge ({:.3g} m^3): "
        "reduce holes.region_radius",
        v0, v_max));
  // A gas that starts in V0 still holds E (V0 / V_max)^(gamma - 1) at the bubble's maximum.
  return p_h * (v_max - v0) / (1 - std::pow(v0 / v_max, b.explosive->gamma - 1)) / mQ;
}

std::vector<Fragment> fragments(const FieldSetup& s) {
  auto f = split_rock_mass(s.bench.broken_zone(), s.sizes, s.x_min, s.x_max, s.seed);
  for (auto& x : f) x.edges -= Vec3{s.joint_aperture, s.joint_aperture, s.joint_aperture};
  return f;
}

int layer_of(const FieldBench& b, const Vec3& c) {
  return std::clamp(int(3 * c.z / b.height), 0, 2);
}

void build_dem(dem::System& s, const FieldSetup& f, const std::vector<Fragment>& frags) {
  const FieldBench& b = f.bench;
  s.add_material(f.rock);
  s.set_interaction(0, 0, f.rock_contact);
  const Box d = b.domain();
  s.add_wall(dem::Wall::box("domain", d.lo, d.hi + Vec3{0, 0, 20.0}, true));
  for (const Box& r : b.rock()) s.add_wall(dem::Wall::box("rock", r.lo, r.hi, false));
  for (std::size_t i = 0; i < frags.size(); ++i) {
    const Fragment& x = frags[i];
    const double e_min = std::min({x.edges.x, x.edges.y, x.edges.z});
    const int t = s.add_template(dem::Template::rounded_cuboid(
        fmt::format("fragment_{}", i), x.edges, f.rounding_fraction * e_min, f.rock_density));
    s.add_clump(t, x.centre, {}, {}, {}, layer_of(b, x.centre));
  }
}

uwb::Grid build_grid(const FieldSetup& f) {
  const FieldBench& b = f.bench;
  const Box d = b.domain(), z = b.broken_zone();
  const double R = b.bubble_radius();
  // Fine over the broken zone and a bubble radius around it (the bubbles and the first flight).
  const Vec3 lo{z.lo.x, z.lo.y - R, 0}, hi{z.hi.x + 2 * R, z.hi.y + R, z.hi.z + 2 * R};
  std::array<std::vector<double>, 3> n;
  for (int a = 0; a < 3; ++a)
    n[a] = uwb::graded_nodes(d.lo[a], d.hi[a], f.cell, std::max(lo[a], d.lo[a]),
                             std::min(hi[a], d.hi[a]), f.fine_cell);
  return uwb::Grid(n[0], n[1], n[2]);
}

fluid::FluidParams fluid_params(const FieldSetup& f) {
  const FieldBench& b = f.bench;
  fluid::FluidParams p = f.fluid;
  p.water_level = b.water_level();
  for (const Box& r : b.rock()) p.obstacles.push_back(r);
  const blast::Explosive gas = b.explosive->products();
  p.charge = {gas.gamma, blast::gas_constant(gas)};
  for (int k = 0; k < b.holes; ++k) {
    fluid::GasRegion r;
    r.shape = fluid::GasRegion::Shape::Cylinder;
    const Box cb = b.charge_region_bounds(k);
    r.center = cb.center(), r.radius = b.region_radius, r.height = cb.hi.z - cb.lo.z;
    r.pressure = p.p_atm + p.gauge_pressure, r.temperature = p.T_air;  // until the pores are known
    r.start_time = k * b.delay;
    p.gas_regions.push_back(r);
  }
  return p;
}

}  // namespace uwb::scenario::field
