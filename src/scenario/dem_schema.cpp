// The keys of kind = "dem": materials, interactions, clump templates, fills, walls, body
// accelerations, output and checkpoints.
#include "dem_schema.hpp"

#include <fmt/format.h>

#include "uwblast/dem/case_section.hpp"
#include "uwblast/scenario/restart.hpp"

namespace uwb::scenario {
namespace {

using config::Type;
const std::vector<double> kZero3{0, 0, 0};

void material_keys(config::Section& d) {
  auto& m = d.array("material", "Materials (elastic constants).");
  m.string("name").doc("Name used by templates, walls and interactions.");
  m.real("youngs_modulus", "Pa").def(2.12e10).gt(0).doc("Young's modulus E.");
  m.real("poisson_ratio", "-").def(0.25).gt(-1).lt(0.5).doc("Poisson ratio nu.");
}

void interaction_keys(config::Section& d) {
  auto& in = d.array("interaction",
                     "Contact properties of a pair of materials; every pair must be listed.");
  in.string("a").doc("First material.");
  in.string("b").doc("Second material (may equal a).");
  in.real("restitution", "-").def(0.12).gt(0).le(1).doc("Coefficient of restitution e.");
  in.real("friction", "-").def(0.5).ge(0).doc("Static (Coulomb) friction mu_s.");
  in.real("rolling_friction", "-").def(0.01).ge(0).doc("Rolling friction mu_r.");
}

void template_keys(config::Section& d) {
  auto& t = d.array("template", "Clump templates (a single sphere is a clump of one).");
  t.variant_key = "shape";
  t.string("name").doc("Name used by fills.");
  t.string("shape")
      .one_of({"sphere", "cube_block", "spheres", "rounded_box"})
      .doc("How the clump is built (rounded_box: the flat-faced block, docs/theory.md).");
  t.string("material").doc("Material of its spheres.");
  t.real("density", "kg/m^3")
      .def(2100.0)
      .gt(0)
      .doc("Density (of the cube for cube_block, of the spheres otherwise).");
  t.real("mass", "kg").def(0.0).ge(0).doc("Override of the mass (0 = from the shape).");
  t.real("volume", "m^3")
      .def(0.0)
      .ge(0)
      .doc("Override of the displaced fluid volume (0 = from the shape).");
  t.vec3("inertia", "kg m^2")
      .def(kZero3)
      .doc("Override of the principal moments (0,0,0 = from the shape).");
  t.variant("sphere", "radius", Type::Real, "m").gt(0).doc("Sphere radius.");
  t.variant("cube_block", "edge", Type::Real, "m").def(0.01).gt(0).doc("Cube edge a.");
  t.variant("cube_block", "sphere_radius", Type::Real, "m")
      .def(2.5e-3)
      .gt(0)
      .doc("Radius of the 8 spheres.");
  t.variant("cube_block", "sphere_offset", Type::Real, "m")
      .def(2.5e-3)
      .ge(0)
      .doc("Sphere centres at (+-o, +-o, +-o).");
  t.variant("rounded_box", "edge", Type::Real, "m").def(0.01).gt(0).doc("Cube edge a.");
  t.variant("rounded_box", "rounding", Type::Real, "m").def(5e-4).gt(0).doc("Edge rounding.");
  t.variant("spheres", "radii", Type::RealList, "m").doc("Sphere radii.");
  t.variant("spheres", "offsets", Type::RealList, "m")
      .doc("Sphere centres x1 y1 z1 x2 y2 z2 ... (shifted to the centre of mass).");
}

void fill_keys(config::Section& d) {
  auto& f = d.array("fill", "Particle factories.");
  f.variant_key = "shape";
  f.string("template").doc("Template to place.");
  f.string("shape")
      .one_of({"lattice", "random"})
      .doc("lattice: a neat stack; random: random places and orientations.");
  f.vec3("velocity", "m/s").def(kZero3).doc("Initial velocity.");
  f.integer("tag").def(0LL).doc("Tag (lattice: added to the layer index along z).");
  f.variant("lattice", "first_centre", Type::Vec3, "m").doc("Centre of the first clump.");
  f.variant("lattice", "spacing", Type::Vec3, "m").doc("Centre spacing along x, y, z.");
  f.variant("lattice", "count", Type::Vec3, "-").doc("Clumps along x, y, z (whole numbers).");
  f.variant("random", "count", Type::Int, "-").ge(1).doc("Number of clumps.");
  f.variant("random", "lo", Type::Vec3, "m").doc("Region low corner (a cylinder uses lo.z).");
  f.variant("random", "hi", Type::Vec3, "m").doc("Region high corner (a cylinder uses hi.z).");
  f.variant("random", "cylinder_radius", Type::Real, "m")
      .def(0.0)
      .ge(0)
      .doc("> 0: a vertical cylinder region.");
  f.variant("random", "centre", Type::Vec3, "m").def(kZero3).doc("Cylinder axis position (x, y).");
  f.variant("random", "min_gap", Type::Real, "m")
      .def(0.0)
      .ge(0)
      .doc("Gap between bounding spheres.");
  f.variant("random", "seed", Type::Int, "-").def(1LL).ge(0).doc("Random seed.");
}

void wall_keys(config::Section& d) {
  auto& w = d.array("wall",
                    "Analytic walls; each moves with `velocity` from its t = 0 position and acts "
                    "for t_on <= t < t_off.");
  w.variant_key = "shape";
  w.string("name").doc("Wall name (for messages).");
  w.string("shape")
      .one_of({"plane", "box", "cylinder"})
      .doc("plane; box (inside or outside); cylinder: a finite thin shell.");
  w.string("material").doc("Wall material.");
  w.vec3("velocity", "m/s").def(kZero3).doc("Translation velocity.");
  w.real("move_from", "s").def(0.0).doc("The wall moves with `velocity` from this time on.");
  w.real("t_on", "s").def(-1e30).doc("Switched on at this time.");
  w.real("t_off", "s").def(1e30).doc("Switched off (released) at this time.");
  w.variant("plane", "point", Type::Vec3, "m").doc("A point on the plane.");
  w.variant("plane", "normal", Type::Vec3, "-").doc("Normal towards the particles.");
  w.variant("box", "lo", Type::Vec3, "m").doc("Low corner.");
  w.variant("box", "hi", Type::Vec3, "m").doc("High corner.");
  w.variant("box", "inside", Type::Bool)
      .def(true)
      .doc("Particles inside the box (else outside a solid block).");
  w.variant("cylinder", "base", Type::Vec3, "m").doc("Centre of the base circle.");
  w.variant("cylinder", "axis", Type::Vec3, "-")
      .def(std::vector<double>{0, 0, 1})
      .doc("Axis direction.");
  w.variant("cylinder", "radius", Type::Real, "m").gt(0).doc("Radius.");
  w.variant("cylinder", "length", Type::Real, "m").gt(0).doc("Length along the axis.");
}

void body_acceleration_keys(config::Section& d) {
  auto& b = d.array("body_acceleration", "Extra body accelerations (e.g. a blast-like push).");
  b.vec3("accel", "m/s^2").doc("Acceleration (times the profile).");
  b.string("profile")
      .def(std::string("uniform"))
      .one_of({"uniform", "linear"})
      .doc("linear: scaled by (dot(X, axis) - origin) / length at the clump centre X.");
  b.vec3("axis", "-").def(std::vector<double>{0, 0, 1}).doc("Direction of the linear profile.");
  b.real("origin", "m").def(0.0).doc("Where the linear profile is zero.");
  b.real("length", "m").def(1.0).gt(0).doc("Where the linear profile is one (origin + length).");
  b.real("t_on", "s").def(0.0).doc("Start.");
  b.real("t_off", "s").def(1e30).doc("End.");
}

}  // namespace

void dem_case_schema(config::Section& root) {
  auto& d = root.sub("dem", "The DEM system: blocks as rigid multi-sphere clumps (SPEC 2.1).");
  d.real("end_time", "s")
      .def(0.05)
      .gt(0)
      .doc("Simulated time; the run takes round(end_time / dt) steps.");
  dem::declare_dem_keys(d);
  d.vec3("gravity", "m/s^2")
      .def(std::vector<double>{0, 0, -9.81})
      .doc("Gravitational acceleration.");
  d.vec3("bounds_lo", "m")
      .def(std::vector<double>{-1e3, -1e3, -1e3})
      .doc("A clump leaving the box bounds_lo..bounds_hi stops the run.");
  d.vec3("bounds_hi", "m").def(std::vector<double>{1e3, 1e3, 1e3}).doc("See bounds_lo.");
  material_keys(d);
  interaction_keys(d);
  template_keys(d);
  fill_keys(d);
  wall_keys(d);
  body_acceleration_keys(d);
  d.real("rebalance_above", "-")
      .def(1.25)
      .ge(0)
      .doc(
          "Over MPI ranks: when the busiest rank has more than this times the mean block work "
          "(the blocks' contacts, awake or asleep; checked at every energy sample), the blocks "
          "are shared out again by a work-weighted bisection of where they are then; 0: never.");
  auto& o = d.sub("output", "DEM output.");
  o.real("vtk_interval", "s").def(1e-3).ge(0).doc("Spacing of particle VTK frames (0 = none).");
  o.real("energy_interval", "s").def(1e-4).gt(0).doc("Spacing of rows in series/dem_energy.csv.");
  declare_checkpoint_keys(root.sub("run", "Checkpoints (`uwblast resume DIR`)."), 600);
}

}  // namespace uwb::scenario
