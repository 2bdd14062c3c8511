#pragma once
// The DEM library's part of a case file: the keys of the DEM engine (step, skin, contact models,
// sleeping) and the block material (elastic constants, contact coefficients, the multi-sphere
// block). Every case kind that runs blocks declares them through these functions, so a key has
// one name, one default and one doc everywhere; a kind passes its own defaults only where its
// results depend on them (and says why at the call).
#include <string>

#include "uwblast/core/config.hpp"
#include "uwblast/dem/types.hpp"

namespace uwb::dem {

/// Defaults of the DEM keys that differ between case kinds.
struct DemKeyDefaults {
  double dt = 0;  // s; 0 = rayleigh_fraction x the Rayleigh time
  double skin = 0.5e-3;  // m, the Verlet skin (the study's blocks: 10 mm)
  // The default block's normal law: the flat-faced block is verified with the clipped law (a
  // pull at opening contacts levers a cube over its edge; docs/theory.md).
  std::string normal_model = "hertz_clipped";
  std::string rolling_model = "cdt";  // a name from the rolling-model registry
  double sleep_speed = 0;             // m/s; 0 = no sleeping
  double sleep_after = 0;             // s
};

/// Declares in `dem`: dt, rayleigh_fraction, skin, normal_model, tangential_model,
/// rolling_model (allowed values and docs from the contact-law registries), sleep_speed,
/// sleep_time, sleep_after, wake_force.
void declare_dem_keys(config::Section& dem, const DemKeyDefaults& defaults = {});
/// Params from the checked `dem` table (gravity and bounds keep Params' defaults: the kind's).
Params dem_params(const config::Table& dem);

/// Defaults of the block material that differ between case kinds.
struct BlockMaterialDefaults {
  double rolling_friction = 0.01;  // the study's mu_r (SPEC 1)
};

/// Declares in `blocks`: density, youngs_modulus, poisson_ratio, restitution, friction,
/// rolling_friction, shape, rounding, spheres_per_edge, sphere_radius, sphere_offset.
void declare_block_material(config::Section& blocks, const BlockMaterialDefaults& defaults = {});

struct BlockMaterial {
  Material material;        // elastic constants
  Interaction interaction;  // block-block (and, in the kinds, block-wall unless they say)
  double density = 0;       // kg/m^3
};
BlockMaterial block_material(const config::Table& blocks);
/// The block: a cube of `edge`; shape = rounded_box: the flat-faced block of the rounding
/// radius; else n x n x n spheres (the keys' radius and offset, 0 = filling
/// the cube) with the solid cube's mass, inertia and volume. Sphere sizes that stick out of the
/// cube or leave gaps are an error naming the key.
Template block_template(const config::Table& blocks, double edge, int material);
/// The flat-faced cube of `edge` from a table's `rounding` and `density` keys (a rounding above
/// edge / 2 is an error naming the key).
Template rounded_box_template(const config::Table& t, const std::string& name, double edge,
                              int material);

}  // namespace uwb::dem
