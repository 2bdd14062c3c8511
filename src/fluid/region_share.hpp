#pragma once
// The charge-gas regions' share of a cell, by sub-sampling: one rule for the fill at t = 0 and
// for a delayed region filled later.
#include <cmath>

#include "uwblast/fluid/params.hpp"

namespace uwb::fluid {

inline bool inside(const GasRegion& r, const Vec3& x) {
  const Vec3 d = x - r.center;
  switch (r.shape) {
    case GasRegion::Shape::Sphere:
      return norm2(d) <= r.radius * r.radius;
    case GasRegion::Shape::Cylinder:
      return d.x * d.x + d.y * d.y <= r.radius * r.radius && std::abs(d.z) <= 0.5 * r.height;
    case GasRegion::Shape::Box:
      return std::abs(d.x) <= 0.5 * r.size.x && std::abs(d.y) <= 0.5 * r.size.y &&
             std::abs(d.z) <= 0.5 * r.size.z;
  }
  return false;
}

/// Share of the cell [a, b] where `in(x)` holds, by 4^3 sub-samples at the centres of a regular
/// sub-grid.
template <class In>
double sampled_share(const Vec3& a, const Vec3& b, In&& in) {
  constexpr int sub = 4;
  int n = 0;
  for (int s = 0; s < sub * sub * sub; ++s) {
    const Vec3 x{a.x + (b.x - a.x) * ((s % sub) + 0.5) / sub,
                 a.y + (b.y - a.y) * ((s / sub % sub) + 0.5) / sub,
                 a.z + (b.z - a.z) * ((s / (sub * sub)) + 0.5) / sub};
    n += in(x) ? 1 : 0;
  }
  return double(n) / (sub * sub * sub);
}

}  // namespace uwb::fluid
