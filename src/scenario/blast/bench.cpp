#include "uwblast/scenario/blast/bench.hpp"

#include <cmath>

namespace uwb::scenario::blast {

const std::array<const char*, 3> kLayerNames = {"lower", "middle", "upper"};

Box BenchGeometry::bench() const {
  const double yc = 0.5 * tank.y;
  return {{bench_front - bench_length, yc - 0.5 * bench_width, 0.0},
          {bench_front, yc + 0.5 * bench_width, bench_height}};
}

Box BenchGeometry::cavity_box() const {
  const double yc = 0.5 * tank.y;
  return {{bench_front - cavity.x, yc - 0.5 * cavity.y, bench_height - cavity.z},
          {bench_front, yc + 0.5 * cavity.y, bench_height}};
}

Vec3 BenchGeometry::hole_axis() const {
  return {bench_front - burden, 0.5 * tank.y, bench_height - cavity.z};
}

// The plug fills the hole that cut_hole opens: one block column on the axis (the charge's
// energy-equivalent region, charge_radius, is wider and overlaps the blocks around it).
Box BenchGeometry::stemming() const {
  const Vec3 a = hole_axis();
  const double h = 0.5 * block_size;
  return {{a.x - h, a.y - h, bench_height - stemming_length}, {a.x + h, a.y + h, bench_height}};
}

Box BenchGeometry::charge_region_bounds() const {
  const Vec3 a = hole_axis();
  return {{a.x - charge_radius, a.y - charge_radius, a.z},
          {a.x + charge_radius, a.y + charge_radius, bench_height - stemming_length}};
}

double BenchGeometry::charge_region_volume() const {
  const Box b = charge_region_bounds();
  return M_PI * charge_radius * charge_radius * (b.hi.z - b.lo.z);
}

std::vector<Vec3> BenchGeometry::block_centres() const {
  const Box c = cavity_box();
  const int n = blocks_per_edge;
  const double a = block_size;
  // Centre the lattice in the cavity (it fills it exactly with the defaults).
  const Vec3 o =
      c.lo + 0.5 * (c.size() - Vec3{n * a, n * a, c.size().z}) + Vec3{0.5 * a, 0.5 * a, 0.5 * a};
  std::vector<Vec3> r;
  r.reserve(std::size_t(n) * n * n);
  const Vec3 axis = hole_axis();
  for (int k = 0; k < n; ++k)
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i) {
        Vec3 p = o + Vec3{i * a, j * a, k * a};
        if (cut_hole && std::fabs(p.x - axis.x) < 0.5 * a + 1e-9 &&
            std::fabs(p.y - axis.y) < 0.5 * a + 1e-9)
          continue;  // the hole's column: charge below, stemming plug above
        r.push_back(p);
      }
  return r;
}

int layer_of(const BenchGeometry& g, const Vec3& p) {
  const Box c = g.cavity_box();
  const double h = g.blocks_per_edge * g.block_size;
  const double f = (p.z - c.lo.z) / h;
  return f < 1.0 / 3 ? 0 : (f < 2.0 / 3 ? 1 : 2);
}

std::vector<int> front_group(const BenchGeometry& g, const GroupSelection& s,
                             const std::vector<Vec3>& init) {
  double xmax = -1e300;
  for (auto& p : init) xmax = std::max(xmax, p.x);
  const Vec3 a = g.hole_axis();
  std::vector<int> r;
  for (int i = 0; i < int(init.size()); ++i) {
    const Vec3& p = init[i];
    if (p.x > xmax - 0.5 * g.block_size && std::fabs(p.y - a.y) <= s.front_half_width + 1e-9 &&
        p.z >= s.front_z_lo - 1e-9 && p.z <= s.front_z_hi + 1e-9)
      r.push_back(i);
  }
  return r;
}

std::vector<int> top_group(const BenchGeometry& g, const GroupSelection& s,
                           const std::vector<Vec3>& init) {
  double zmax = -1e300;
  for (auto& p : init) zmax = std::max(zmax, p.z);
  const Vec3 a = g.hole_axis();
  std::vector<int> r;
  for (int i = 0; i < int(init.size()); ++i) {
    const Vec3& p = init[i];
    if (p.z > zmax - 0.5 * g.block_size && std::fabs(p.x - a.x) <= s.top_half_width + 1e-9 &&
        std::fabs(p.y - a.y) <= s.top_half_width + 1e-9)
      r.push_back(i);
  }
  return r;
}

}  // namespace uwb::scenario::blast
