// The case-file schema of kind = "field": the bench, its holes and explosive, the rock and its
// fragments, the fluid and coupling, the run. Defaults: issue 17's channel bench (about 5 m of
// row, 3 holes of 1 kg, 25 ms delays, 8 m of water, blocks of 0.1-0.4 m).
#include "uwblast/cfddem/case_section.hpp"
#include "uwblast/dem/case_section.hpp"
#include "uwblast/fluid/case_section.hpp"
#include "uwblast/scenario/blast/grain_burn.hpp"
#include "uwblast/scenario/field/setup.hpp"
#include "uwblast/scenario/restart.hpp"

namespace uwb::scenario::field {
namespace {

void bench_keys(config::Section& root) {
  auto& b = root.sub("bench",
                     "The rock bench under water: x along the channel (the throw), y along the "
                     "row, z up from the grade (the channel's floor).");
  b.real("height", "m").def(1.5).gt(0).doc("Bench height above the grade.");
  b.real("water_depth", "m").def(8.0).gt(0).doc("Water over the bench's top.");
  b.real("burden", "m").def(1.0).gt(0).doc("Hole row to the free face.");
  b.real("broken_depth", "m")
      .def(0.0)
      .ge(0)
      .doc("The broken zone from the face back (0: twice the burden, the holes at its middle).");
  b.real("row_length", "m").def(5.0).gt(0).doc("Length of the broken row along y.");
  b.real("front_margin", "-")
      .def(6.0)
      .gt(0)
      .doc(
          "Water ahead of the face, in Cole bubble radii of one charge (at 3 the default bench's "
          "blocks reached the domain's end, 3.3 m ahead; docs/validation.md).");
  b.real("side_margin", "-")
      .def(1.5)
      .gt(0)
      .doc("Rock and water beside the row's ends, in Cole bubble radii.");
  b.real("back_margin", "m").def(0.5).gt(0).doc("Unbroken rock kept behind the broken zone.");
  b.real("air_gap", "m").def(1.0).gt(0).doc("Air over the water (the top is an outlet).");
}

void hole_keys(config::Section& root) {
  auto& h = root.sub("holes", "The row of vertical holes, fired one after the other.");
  h.integer("count").def(3LL).ge(1).le(100).doc("Holes in the row (spacing: row_length / count).");
  h.real("diameter", "m").def(0.051).gt(0).doc("Hole diameter (sets the charge column's length).");
  h.real("charge_mass", "kg").def(1.0).gt(0).doc("Explosive per hole.");
  h.real("delay", "s").def(0.025).ge(0).doc("Delay between successive holes (the first at 0).");
  h.string("explosive")
      .def(std::string("emulsion"))
      .one_of(explosive_names())
      .doc(
          "The explosive (docs/theory.md, \"Field-scale inputs\"): anfo or emulsion detonate "
          "(each hole's gas at once, with eta and region_energy); black_powder deflagrates: "
          "each hole's grains burn at Vieille's rate at its own bubble's pressure, the products "
          "at the flame temperature (the laboratory's charge.model = vieille, hole by hole).");
  h.real("eta", "-")
      .def(0.38)
      .gt(0)
      .le(1)
      .doc(
          "Share of the heat of explosion in the gas bubble: 0.38, the bubble energy of Cole's "
          "R_max = 3.38 (W / Z)^(1/3) m (1.58 MJ per kg of TNT; Underwater Explosions, 1948; "
          "docs/theory.md).");
  h.string("region_energy")
      .def(std::string("bubble"))
      .one_of({"bubble", "eta"})
      .doc(
          "What the gas region holds: bubble (the energy that makes its bubble the one a charge "
          "of eta m Q makes, its large start volume counted; docs/theory.md) or eta (eta m Q, "
          "the laboratory's rule: a smaller bubble).");
  h.real("region_radius", "m")
      .def(0.3)
      .gt(0)
      .doc(
          "Radius of the energy-equivalent gas region on each hole's axis (a modelling choice, "
          "as the laboratory's charge_radius: at least a fine cell and a half).");
  blast::declare_grain_burn_keys(h, "explosive = black_powder: ");
}

void rock_keys(config::Section& root) {
  auto& r = root.sub("rock", "The rock and its fragments (flat-faced cuboids).");
  r.real("density", "kg/m^3").def(2650.0).gt(0).doc("Rock density (granite, limestone).");
  r.real("youngs_modulus", "Pa").def(5.0e10).gt(0).doc("Young's modulus (granite 40-70 GPa).");
  r.real("poisson_ratio", "-").def(0.25).gt(-1).lt(0.5).doc("Poisson ratio.");
  r.real("restitution", "-")
      .def(0.3)
      .gt(0)
      .le(1)
      .doc("Coefficient of restitution of rock impacts.");
  r.real("friction", "-").def(0.6).ge(0).doc("Joint friction (tan 31 deg, a rough rock joint).");
  r.real("rounding_fraction", "-")
      .def(0.05)
      .gt(0)
      .le(0.5)
      .doc("Rounding radius of a fragment's edges, as a share of its smallest edge.");
  r.real("joint_aperture", "m")
      .def(0.002)
      .ge(0)
      .doc(
          "Open joints between the fragments: each is this much smaller than its cell of the "
          "partition along every edge (the blast dilates the rock; closed joints would leave "
          "every vertical face at exactly zero overlap, touching or not by round-off).");
  r.real("x_min", "m").def(0.1).gt(0).doc("Smallest fragment modelled (finer rock is left out).");
  r.real("x_max", "m").def(0.4).gt(0).doc("Largest fragment.");
  r.real("x50", "m").def(0.0).ge(0).doc("Median fragment size (0: Kuz-Ram from the design).");
  r.real("uniformity", "-")
      .def(0.0)
      .ge(0)
      .doc("Rosin-Rammler uniformity n (0: Kuz-Ram from the design).");
  r.real("rock_factor", "-")
      .def(7.0)
      .gt(0)
      .doc("Kuz-Ram rock factor A (Cunningham 1987: 7 medium, 10 hard and fissured rock).");
  r.integer("seed").def(1LL).ge(0).doc("Seed of the partition of the broken zone.");
}

void solver_keys(config::Section& root) {
  auto& d = root.sub("dem", "The fragments' DEM engine.");
  dem::declare_dem_keys(d, {.dt = 0, .skin = 0.01, .sleep_speed = 0.01, .sleep_after = 0.3});
  d.real("settle_time", "s")
      .def(0.05)
      .ge(0)
      .doc("Settling of the fragments under gravity and buoyancy before the first hole.");
  auto& f = root.sub("fluid", "Water and gas on the channel's grid.");
  f.real("fine_cell", "m")
      .def(0.2)
      .gt(0)
      .doc(
          "Cell size over the bench and the bubbles' reach (about the median fragment: the "
          "volume-averaged coupling needs cells no smaller than the blocks, as the study's).");
  f.real("cell", "m").def(0.4).gt(0).doc("Cell size elsewhere.");
  f.string("partition")
      .def(std::string("by_phase"))
      .one_of({"by_phase", "by_sum"})
      .doc(
          "Over MPI ranks: the cuts balance the cells and the blocks' work each on its own "
          "(by_phase: the fluid's stages and the DEM's steps wait for each other), or their sum.");
  // The step cap scaled from the study's 5e-5 s by the bubble period (Cole: 0.16 s for 1 kg of
  // emulsion at 9 m against the tank's 25 ms).
  fluid::declare_fluid_keys(f, 3e-4);
  cfddem::declare_coupling_section(root);
}

void run_keys(config::Section& root) {
  auto& r = root.sub("run", "Run control and output.");
  r.real("end_time", "s")
      .def(0.3)
      .gt(0)
      .doc(
          "Simulated time (the default: past the last hole's first bubble collapse); the run "
          "ends earlier when every block rests.");
  r.real("rest_speed", "m/s").def(0.05).gt(0).doc("A block faster than this is moving.");
  r.real("series_interval", "s").def(1e-3).gt(0).doc("Spacing of the rows of series/field.csv.");
  r.real("vtk_interval", "s").def(0.01).gt(0).doc("Spacing of the VTK frames.");
  declare_checkpoint_keys(r, 600);
}

}  // namespace

void add_field_schema(config::Section& root) {
  bench_keys(root);
  hole_keys(root);
  rock_keys(root);
  solver_keys(root);
  run_keys(root);
}

}  // namespace uwb::scenario::field
