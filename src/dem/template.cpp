// Clump templates and wall factories.
#include <algorithm>
#include <cmath>

#include "uwblast/core/error.hpp"
#include "uwblast/dem/types.hpp"

namespace uwb::dem {

double Template::equivalent_diameter() const {
  return std::cbrt(6.0 * volume / M_PI);
}

Template Template::from_spheres(std::string name, std::vector<SphereSpec> spheres, double density) {
  if (spheres.empty()) throw Error("DEM template '" + name + "': no spheres");
  Template t;
  t.name = std::move(name);
  double m = 0;
  Vec3 com;
  for (auto& s : spheres) {
    if (!(s.radius > 0)) throw Error("DEM template '" + t.name + "': sphere radius must be > 0");
    const double ms = density * 4.0 / 3.0 * M_PI * s.radius * s.radius * s.radius;
    m += ms;
    com += ms * s.offset;
  }
  com = com / m;
  std::array<double, 6> I{};
  for (auto& s : spheres) {
    s.offset -= com;
    const double ms = density * 4.0 / 3.0 * M_PI * s.radius * s.radius * s.radius;
    const double i0 = 0.4 * ms * s.radius * s.radius;
    const Vec3 d = s.offset;
    I[0] += i0 + ms * (d.y * d.y + d.z * d.z);
    I[1] += i0 + ms * (d.x * d.x + d.z * d.z);
    I[2] += i0 + ms * (d.x * d.x + d.y * d.y);
    I[3] -= ms * d.x * d.y;
    I[4] -= ms * d.x * d.z;
    I[5] -= ms * d.y * d.z;
  }
  t.spheres = std::move(spheres);
  t.mass = m;
  t.inertia = I;
  t.volume = m / density;
  return t;
}

Template Template::sphere(std::string name, double radius, double density, int material) {
  return from_spheres(std::move(name), {{{}, radius, material}}, density);
}

Template Template::cube_block(std::string name, double edge, double density, double sphere_radius,
                              double offset, int material) {
  Template t;
  t.name = std::move(name);
  for (int k = 0; k < 8; ++k)
    t.spheres.push_back(
        {{(k & 1 ? 1 : -1) * offset, (k & 2 ? 1 : -1) * offset, (k & 4 ? 1 : -1) * offset},
         sphere_radius,
         material});
  t.volume = edge * edge * edge;
  t.mass = density * t.volume;
  const double i = t.mass * edge * edge / 6.0;
  t.inertia = {i, i, i, 0, 0, 0};
  return t;
}

Template Template::cube_grid(std::string name, double edge, double density, int n,
                             double sphere_radius, double offset, int material) {
  if (n < 2) throw Error("DEM template '" + name + "': a cube grid needs >= 2 spheres per edge");
  if (!(sphere_radius > 0) || !(offset > 0))
    throw Error("DEM template '" + name + "': sphere radius and offset must be > 0");
  Template t;
  t.name = std::move(name);
  const double step = 2.0 * offset / (n - 1);
  // x fastest, as cube_block orders its spheres (n = 2 gives the same template).
  for (int k = 0; k < n; ++k)
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i)
        t.spheres.push_back({{-offset + i * step, -offset + j * step, -offset + k * step},
                             sphere_radius,
                             material});
  t.volume = edge * edge * edge;
  t.mass = density * t.volume;
  const double inertia = t.mass * edge * edge / 6.0;
  t.inertia = {inertia, inertia, inertia, 0, 0, 0};
  return t;
}

Template Template::rounded_box(std::string name, double edge, double rounding, double density,
                               int material) {
  if (!(edge > 0) || !(rounding > 0) || !(rounding <= 0.5 * edge))
    throw Error("DEM template '" + name + "': a rounded box needs 0 < rounding <= edge / 2");
  Template t;
  t.name = std::move(name);
  t.box = BoxShape{{0.5 * edge, 0.5 * edge, 0.5 * edge}, rounding, material};
  t.volume = edge * edge * edge;
  t.mass = density * t.volume;
  const double i = t.mass * edge * edge / 6.0;
  t.inertia = {i, i, i, 0, 0, 0};
  return t;
}

Template Template::rounded_cuboid(std::string name, Vec3 edges, double rounding, double density,
                                  int material) {
  const double e_min = std::min({edges.x, edges.y, edges.z});
  if (!(e_min > 0) || !(rounding > 0) || !(rounding <= 0.5 * e_min))
    throw Error("DEM template '" + name +
                "': a rounded cuboid needs edges > 0 and 0 < rounding <= the smallest edge / 2");
  Template t;
  t.name = std::move(name);
  t.box = BoxShape{0.5 * edges, rounding, material};
  t.volume = edges.x * edges.y * edges.z;
  t.mass = density * t.volume;
  const Vec3 e2{edges.x * edges.x, edges.y * edges.y, edges.z * edges.z};
  t.inertia = {t.mass * (e2.y + e2.z) / 12,
               t.mass * (e2.x + e2.z) / 12,
               t.mass * (e2.x + e2.y) / 12,
               0,
               0,
               0};
  return t;
}

void Template::set_material(int m) {
  for (auto& s : spheres) s.material = m;
  if (box) box->material = m;
}

Wall Wall::plane(std::string name, Vec3 point, Vec3 normal, int material) {
  Wall w;
  w.name = std::move(name);
  w.shape = WallShape::Plane;
  w.point = point;
  w.normal = normalized(normal);
  w.material = material;
  return w;
}

Wall Wall::box(std::string name, Vec3 lo, Vec3 hi, bool inside, int material) {
  Wall w;
  w.name = std::move(name);
  w.shape = WallShape::Box;
  w.point = lo;
  w.hi = hi;
  w.inside = inside;
  w.material = material;
  return w;
}

Wall Wall::cylinder(std::string name, Vec3 base, Vec3 axis, double radius, double length,
                    int material) {
  Wall w;
  w.name = std::move(name);
  w.shape = WallShape::Cylinder;
  w.point = base;
  w.normal = normalized(axis);
  w.radius = radius;
  w.length = length;
  w.material = material;
  return w;
}

}  // namespace uwb::dem
