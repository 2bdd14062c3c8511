// The DEM keys and the block material of the case files.
#include "uwblast/dem/case_section.hpp"

#include <fmt/format.h>

#include "contact_law.hpp"

namespace uwb::dem {

void declare_dem_keys(config::Section& d, const DemKeyDefaults& def) {
  d.real("dt", "s").def(def.dt).ge(0).doc(
      "Time step; 0 = rayleigh_fraction x the Rayleigh time (a step above 30 % of it warns).");
  d.real("rayleigh_fraction", "-")
      .def(0.2)
      .gt(0)
      .le(1)
      .doc("Step as a fraction of the Rayleigh time when dt = 0.");
  d.real("skin", "m")
      .def(def.skin)
      .gt(0)
      .doc("Verlet skin of the neighbour lists (rebuilt when a sphere moved skin/2).");
  d.string("normal_model")
      .def(def.normal_model)
      .one_of(law::normal_laws().names())
      .doc("Normal contact law: " + law::normal_laws().doc() + ".");
  d.string("tangential_model")
      .def(std::string("mindlin"))
      .one_of(law::tangential_laws().names())
      .doc("Tangential contact law: " + law::tangential_laws().doc() + ".");
  d.string("rolling_model")
      .def(def.rolling_model)
      .one_of(law::rolling_laws().names())
      .doc("Rolling friction of every contact: " + law::rolling_laws().doc() + ".");
  d.real("sleep_speed", "m/s")
      .def(def.sleep_speed)
      .ge(0)
      .doc(
          "A clump whose speed plus rim speed (v + w r) stays below this for sleep_time is frozen "
          "until a clump touching it moves faster, its external force changes or a wall switches "
          "(0: no sleeping).");
  d.real("sleep_time", "s").def(0.02).ge(0).doc("How long a clump must be slow to fall asleep.");
  d.real("sleep_after", "s").def(def.sleep_after).ge(0).doc("No clump sleeps before this time.");
  d.real("wake_force", "-")
      .def(0.05)
      .gt(0)
      .doc(
          "A change of the external force on a sleeping clump above this fraction of its weight "
          "wakes it.");
}

Params dem_params(const config::Table& d) {
  Params p;
  p.dt = d.real("dt");
  p.rayleigh_fraction = d.real("rayleigh_fraction");
  p.skin = d.real("skin");
  p.model = {d.str("normal_model"), d.str("tangential_model"), d.str("rolling_model")};
  p.sleep_speed = d.real("sleep_speed");
  p.sleep_time = d.real("sleep_time");
  p.sleep_after = d.real("sleep_after");
  p.wake_force = d.real("wake_force");
  return p;
}

void declare_block_material(config::Section& b, const BlockMaterialDefaults& def) {
  b.real("density", "kg/m^3").def(2100.0).gt(0).doc("Block density (cement mortar).");
  b.real("youngs_modulus", "Pa").def(2.12e10).gt(0).doc("Young's modulus E of the blocks.");
  b.real("poisson_ratio", "-").def(0.25).gt(-1).lt(0.5).doc("Poisson ratio nu of the blocks.");
  b.real("restitution", "-").def(0.12).gt(0).le(1).doc("Coefficient of restitution e.");
  b.real("friction", "-")
      .def(0.5)
      .ge(0)
      .doc("Static (Coulomb) friction mu_s (the study's, SPEC 4).");
  b.real("rolling_friction", "-")
      .def(def.rolling_friction)
      .ge(0)
      .doc("Rolling friction mu_r (the torque's model: dem.rolling_model).");
  b.string("shape")
      .def(std::string("rounded_box"))
      .one_of({"sphere_clump", "rounded_box"})
      .doc(
          "Contact shape of the block: rounded_box (the default: a flat-faced cube with edges and "
          "corners rounded by `rounding`; its contacts carry up to one point per corner of a "
          "face and no rolling friction: rolling_friction and dem.rolling_model do not apply to "
          "it; docs/theory.md) or sphere_clump (n x n x n spheres, the keys below). Both have the "
          "solid cube's mass, inertia and volume.");
  b.real("rounding", "m")
      .def(0.5e-3)
      .gt(0)
      .doc("Rounding radius r of the rounded_box's edges and corners (<= edge / 2).");
  b.integer("spheres_per_edge")
      .def(2LL)
      .ge(2)
      .le(4)
      .doc(
          "The block is n x n x n spheres (2 = the study's 8-sphere block; 3 = a sharper cube of "
          "27), always with the solid cube's mass, inertia and volume.");
  b.real("sphere_radius", "m")
      .def(0.0)
      .ge(0)
      .doc("Radius of the spheres; 0 = edge / (2 n): they touch each other and the cube's faces.");
  b.real("sphere_offset", "m")
      .def(0.0)
      .ge(0)
      .doc(
          "Outermost sphere centres at +-offset on each axis, the n centres evenly spaced; 0 = "
          "edge / 2 - sphere_radius (the spheres fill the cube).");
}

BlockMaterial block_material(const config::Table& b) {
  BlockMaterial m;
  m.material = {"block", b.real("youngs_modulus"), b.real("poisson_ratio")};
  m.interaction = {b.real("restitution"), b.real("friction"), b.real("rolling_friction")};
  m.density = b.real("density");
  return m;
}

Template rounded_box_template(const config::Table& t, const std::string& name, double edge,
                              int material) {
  if (t.real("rounding") > 0.5 * edge)
    throw Error(fmt::format("{}: key 'rounding' = {:g} m is more than half the {:g} m edge",
                            t.where("rounding"), t.real("rounding"), edge));
  return Template::rounded_box(name, edge, t.real("rounding"), t.real("density"), material);
}

Template block_template(const config::Table& b, double a, int material) {
  if (b.str("shape") == "rounded_box") return rounded_box_template(b, "block", a, material);
  const int n = int(b.integer("spheres_per_edge"));
  const double r =
      b.real("sphere_radius") > 0 ? b.real("sphere_radius") : Template::filling_radius(a, n);
  const double o = b.real("sphere_offset") > 0 ? b.real("sphere_offset") : 0.5 * a - r;
  const double tol = 1e-9 * a;
  if (o + r > 0.5 * a + tol)
    throw Error(fmt::format(
        "{}: keys 'sphere_radius' = {:g} m, 'sphere_offset' = {:g} m: the spheres stick out of "
        "the {:g} m cube (need offset + radius <= edge / 2)",
        b.where(b.is_set("sphere_radius") ? "sphere_radius" : "sphere_offset"), r, o, a));
  if (!(o > 0) || 2 * o / (n - 1) > 2 * r + tol)
    throw Error(fmt::format(
        "{}: keys 'sphere_radius' = {:g} m, 'sphere_offset' = {:g} m: with {} spheres per edge "
        "the spheres do not touch (need offset > 0 and 2 offset / (n - 1) <= 2 radius)",
        b.where(b.is_set("sphere_offset") ? "sphere_offset" : "sphere_radius"), r, o, n));
  return Template::cube_grid("block", a, b.real("density"), n, r, o, material);
}

}  // namespace uwb::dem
