#pragma once
// kind = "field": the checked case table turned into the pieces of a field-scale shot: the
// bench and its holes, the fragments of the broken row, the rock's DEM material, the fluid grid
// and parameters with one gas region per hole (the later ones delayed).
#include <cstdint>
#include <string>
#include <vector>

#include "uwblast/core/config.hpp"
#include "uwblast/core/grid.hpp"
#include "uwblast/core/schema.hpp"
#include "uwblast/dem/system.hpp"
#include "uwblast/fluid/params.hpp"
#include "uwblast/scenario/blast/charge_model.hpp"
#include "uwblast/scenario/field/bench.hpp"
#include "uwblast/scenario/field/fragmentation.hpp"
#include "uwblast/scenario/field/rock_mass.hpp"

namespace uwb::scenario::field {

void add_field_schema(config::Section& root);

struct FieldSetup {
  FieldBench bench;
  double eta = 0;                   // share of the heat in the bubble
  bool bubble_equivalent = true;    // holes.region_energy = "bubble" (else "eta")
  blast::ChargeModelParams grains;  // a deflagrating explosive's grain burn (holes.grain_*)
  RosinRammler sizes;               // the fragments' sizes (Kuz-Ram unless given)
  bool kuz_ram_sizes = true;        // sizes from the design (else blocks.x50, blocks.uniformity)
  double x_min = 0, x_max = 0;      // m, the sizes the model keeps
  double joint_aperture = 0;        // m, the open joints between fragments
  std::uint64_t seed = 1;           // of the partition of the broken zone
  dem::Material rock;               // elastic constants
  dem::Interaction rock_contact;    // block-block and block-rock
  double rock_density = 0, rounding_fraction = 0;
  double fine_cell = 0, cell = 0;  // m: around the bench and the bubbles, elsewhere
  fluid::FluidParams fluid;        // [fluid]'s keys; the bench's parts come with fluid_params()
  double settle_time = 0, rest_speed = 0;
  static FieldSetup from(const config::Table& t);
};

/// The share of m Q a hole's gas region holds, its pores `pore_volume` (m^3) under the water's
/// pressure `ambient_pressure` (Pa): eta (holes.region_energy = "eta"), or what makes its bubble
/// the one a charge of eta m Q makes (Cole's for eta = 0.38): E_r = p_h (V_max - V0) /
/// (1 - (V0 / V_max)^(gamma - 1)), V_max = eta m Q / p_h (docs/theory.md, "The region's energy").
double region_energy_share(const FieldSetup& f, double pore_volume, double ambient_pressure);

/// The broken zone's fragments (seeded), each joint_aperture smaller than its cell of the
/// partition along every edge.
std::vector<Fragment> fragments(const FieldSetup& s);
/// Layer of a block by its height in the bench: 0 lower, 1 middle, 2 upper third.
int layer_of(const FieldBench& b, const Vec3& centre);

/// The domain (open 20 m above: blocks may fly), the rock as solid boxes, one flat-faced cuboid
/// per fragment (tag: its layer).
void build_dem(dem::System& s, const FieldSetup& f, const std::vector<Fragment>& frags);

/// Rectilinear grid: fine cells over the bench and the bubbles' reach, coarse elsewhere.
uwb::Grid build_grid(const FieldSetup& f);

/// Water to its level, the rock as obstacles, one cylinder gas region per hole (hole k at
/// k * delay) with the explosive's gas; its pressures are placeholders until the pores are known.
fluid::FluidParams fluid_params(const FieldSetup& f);

}  // namespace uwb::scenario::field
