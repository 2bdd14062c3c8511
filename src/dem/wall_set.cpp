// The walls' contact surfaces and switch state.
#include "uwblast/dem/wall_set.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <limits>

#include "uwblast/core/error.hpp"

namespace uwb::dem {

int WallSet::add(Wall w, int num_materials) {
  if (w.material < 0 || w.material >= num_materials)
    throw Error(fmt::format("DEM wall '{}': unknown material {}", w.name, w.material));
  if (w.shape == WallShape::Cylinder && !(w.radius > 0 && w.length > 0))
    throw Error(fmt::format("DEM wall '{}': a cylinder needs radius > 0 and length > 0", w.name));
  walls.push_back(std::move(w));
  return static_cast<int>(walls.size() - 1);
}

void WallSet::build_slots() {
  slots.clear();
  max_speed = 0;
  for (std::size_t w = 0; w < walls.size(); ++w) {
    const Wall& wl = walls[w];
    max_speed = std::max(max_speed, norm(wl.velocity));
    WallSlot s;
    s.wall = static_cast<int>(w);
    if (wl.shape == WallShape::Plane) {
      s.kind = WallSlot::Plane, s.point = wl.point, s.normal = normalized(wl.normal);
      slots.push_back(s);
    } else if (wl.shape == WallShape::Box && wl.inside) {
      for (int k = 0; k < 6; ++k) {
        s.kind = WallSlot::Plane;
        s.point = (k % 2) ? wl.hi : wl.point;
        s.normal = Vec3{};
        s.normal[k / 2] = (k % 2) ? -1.0 : 1.0;
        slots.push_back(s);
      }
    } else if (wl.shape == WallShape::Box) {
      s.kind = WallSlot::BoxOutside, s.point = wl.point, s.hi = wl.hi;
      slots.push_back(s);
    } else {
      s.kind = WallSlot::CylinderShell, s.point = wl.point, s.normal = normalized(wl.normal);
      s.radius = wl.radius, s.length = wl.length;
      slots.push_back(s);
    }
  }
}

void WallSet::set_active(double t) {
  active.resize(walls.size());
  for (std::size_t w = 0; w < walls.size(); ++w) active[w] = walls[w].active(t);
}

bool WallSet::switches_at(double t) const {
  bool switched = false;
  for (std::size_t w = 0; w < walls.size(); ++w)
    switched |= walls[w].active(t) != static_cast<bool>(active[w]);
  return switched;
}

}  // namespace uwb::dem
