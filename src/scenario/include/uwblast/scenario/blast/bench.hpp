#pragma once
// The laboratory bench of SPEC section 1 as plain geometry: tank, bench, cavity with its steel
// plates, stemming, charge region, and the block stack. Every dimension is a parameter with the
// study's value as default; the builders turn it into DEM walls, fluid obstacles and blocks.
#include <array>
#include <string>
#include <vector>

#include "uwblast/core/box.hpp"
#include "uwblast/core/vec3.hpp"

namespace uwb::scenario::blast {

struct BenchGeometry {
  // Tank (corner at the origin), water level; metres.
  Vec3 tank{1.2, 0.6, 0.6};
  double water_level = 0.4;
  // Bench: a concrete cuboid standing on the floor, front face at x = bench_front.
  double bench_front = 0.75, bench_length = 0.3, bench_width = 0.2, bench_height = 0.15;
  // Cavity at the front-top edge, centred in y: edge lengths (x, y, z).
  Vec3 cavity{0.11, 0.11, 0.11};
  double plate_thickness = 0.003;  // steel plates on the cavity's left, right and back faces
  // Blast hole: vertical, burden = distance from the front face; stemmed from the top.
  double burden = 0.055;
  double stemming_length = 0.07;
  double charge_radius = 0.015;  // energy-equivalent region radius around the hole axis
  bool cut_hole = false;         // replace the column of blocks on the axis by charge + plug
  // Blocks.
  double block_size = 0.01;
  int blocks_per_edge = 11;

  Box bench() const;
  Box cavity_box() const;
  Vec3 hole_axis() const;  // (x, y) of the axis, z of the cavity floor
  Box stemming() const;    // the stemming plug: the block column on the axis, above the charge
  Box charge_region_bounds() const;
  double charge_region_volume() const;  // cylinder: pi r^2 (cavity floor .. stemming bottom)
  /// Block centres of the neat stack (lattice fill of the cavity), bottom layer first.
  std::vector<Vec3> block_centres() const;
};

/// Initial layer of a block by height in the stack: 0 lower, 1 middle, 2 upper third.
int layer_of(const BenchGeometry& g, const Vec3& initial_centre);
extern const std::array<const char*, 3> kLayerNames;

/// Which blocks the camera tracked (SPEC 3): "front" = the outermost front layer near the
/// charge height and the hole's y; "top" = the top layer near the hole axis.
struct GroupSelection {
  double front_half_width = 0.015;              // |y - y_axis| <= this
  double front_z_lo = 0.04, front_z_hi = 0.08;  // block centre height range (charge height)
  double top_half_width = 0.015;                // |x - x_axis|, |y - y_axis| <= this
};
std::vector<int> front_group(const BenchGeometry& g, const GroupSelection& s,
                             const std::vector<Vec3>& initial);
std::vector<int> top_group(const BenchGeometry& g, const GroupSelection& s,
                           const std::vector<Vec3>& initial);

}  // namespace uwb::scenario::blast
