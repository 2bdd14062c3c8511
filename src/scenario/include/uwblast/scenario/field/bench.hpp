#pragma once
// The field-scale channel bench (issue 17) as plain geometry: a row of vertical holes behind the
// free face of a rock bench under water, the broken rock of the row as fragments, the unbroken
// rock around it, and a water domain sized from each charge's bubble (Cole's similitude).
//
// Axes: x along the channel (the free face looks along +x, the throw), y along the row, z up;
// the grade (the channel's floor, the holes' bottom) at z = 0. The rock behind the broken zone and
// beside the row stands to the bench's height; ahead of the face the floor is open.
#include <vector>

#include "uwblast/core/box.hpp"
#include "uwblast/scenario/field/explosive.hpp"

namespace uwb::scenario::field {

struct FieldBench {
  // The bench and the water, m.
  double height = 1.5;       // bench height above the grade
  double water_depth = 8.0;  // water over the bench's top
  double burden = 1.0;       // hole row to the free face
  double broken_depth = 0;   // the broken zone from the face back (0: twice the burden)
  double row_length = 5.0;   // the broken row along y
  // The holes.
  int holes = 3;
  double hole_diameter = 0.051;  // m
  double charge_mass = 1.0;      // kg per hole
  double delay = 0.025;          // s between holes, first at t = 0
  double region_radius = 0.3;    // m: the energy-equivalent gas region around each charge
  const Explosive* explosive = nullptr;
  // Water around the bench, in Cole bubble radii of one charge (R_max).
  double front_margin = 6.0, side_margin = 1.5;
  double back_margin = 0.5;  // m of rock kept behind the broken zone
  double air_gap = 1.0;      // m of air over the water

  double zone_depth() const { return broken_depth > 0 ? broken_depth : 2 * burden; }
  double spacing() const { return row_length / holes; }
  /// Length of the charge column at the explosive's loading density.
  double charge_length() const;
  /// Cole's first maximum radius of one charge at its depth (TNT equivalent by heat).
  double bubble_radius() const;
  double x_face() const;
  double y_row_lo() const;  // the row's first end
  double y_axis() const;    // the row's middle (the lateral origin of the pile statistics)
  Box domain() const;
  Box broken_zone() const;
  /// The unbroken rock: behind the broken zone, and beside the row to both domain sides.
  std::vector<Box> rock() const;
  /// (x, y) of hole k's axis, z = 0 (the grade).
  Vec3 hole(int k) const;
  /// Hole k's gas region: a cylinder on its axis, radius region_radius, from the grade to the
  /// top of the charge column or 2 region_radius, whichever is higher.
  Box charge_region_bounds(int k) const;
  double water_level() const { return height + water_depth; }
};

}  // namespace uwb::scenario::field
