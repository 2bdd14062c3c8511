#include "uwblast/scenario/field/bench.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "uwblast/scenario/field/bubble_size.hpp"

namespace uwb::scenario::field {

double FieldBench::charge_length() const {
  const double area = std::numbers::pi * hole_diameter * hole_diameter / 4;
  return charge_mass / (explosive->density * area);
}

double FieldBench::bubble_radius() const {
  const double depth = water_level() - 0.5 * charge_length();  // the charge's centre
  return cole_bubble(explosive->tnt_equivalent(charge_mass), depth).max_radius;
}

double FieldBench::x_face() const {
  return back_margin + zone_depth();
}
double FieldBench::y_row_lo() const {
  return side_margin * bubble_radius();
}
double FieldBench::y_axis() const {
  return y_row_lo() + 0.5 * row_length;
}

Box FieldBench::domain() const {
  const double R = bubble_radius();
  return {{0, 0, 0},
          {x_face() + front_margin * R, row_length + 2 * side_margin * R, water_level() + air_gap}};
}

Box FieldBench::broken_zone() const {
  return {{back_margin, y_row_lo(), 0}, {x_face(), y_row_lo() + row_length, height}};
}

std::vector<Box> FieldBench::rock() const {
  const Box d = domain(), z = broken_zone();
  return {{{d.lo.x, z.lo.y, 0}, {z.lo.x, z.hi.y, height}},
          {{d.lo.x, d.lo.y, 0}, {x_face(), z.lo.y, height}},
          {{d.lo.x, z.hi.y, 0}, {x_face(), d.hi.y, height}}};
}

Vec3 FieldBench::hole(int k) const {
  return {x_face() - burden, y_row_lo() + (k + 0.5) * spacing(), 0};
}

Box FieldBench::charge_region_bounds(int k) const {
  const Vec3 h = hole(k);
  const double top = std::max(charge_length(), 2 * region_radius);
  return {{h.x - region_radius, h.y - region_radius, 0},
          {h.x + region_radius, h.y + region_radius, top}};
}

}  // namespace uwb::scenario::field
