#pragma once
// The test systems of flat-faced cubes shared by the DEM's tests: the mortar material, and a
// heap of 300 cubes at random places and orientations, flying about at up to 1.5 m/s and
// spinning in a box under 20 g (many face, edge and corner contacts within a few thousand
// steps, enough blocks for the parallel loops).
#include "uwblast/core/log.hpp"
#include "uwblast/dem/fill.hpp"
#include "uwblast/dem/system.hpp"

namespace uwb::dem::test {

inline constexpr double kA = 0.01, kR = 0.5e-3;  // cube edge and rounding, m

inline System bench(Params p) {
  log::set_level(log::Level::Warn);
  System s(p);
  s.add_material({"mortar", 2.12e10, 0.25});
  s.set_interaction(0, 0, {0.12, 0.5, 0.0});
  return s;
}

inline System heap(Params p = {}) {
  p.dt = 1e-6;
  p.gravity = {0, 0, -200};
  System s = bench(p);
  s.add_wall(Wall::box("box", {0, 0, 0}, {0.1, 0.1, 0.4}, true));
  RandomFill f;
  f.template_index = s.add_template(Template::rounded_box("cube", kA, kR, 2100));
  f.count = 300;
  f.lo = {0, 0, 0};
  f.hi = {0.1, 0.1, 0.3};
  f.min_gap = 1e-4;
  random_fill(s, f);
  std::uint64_t seed = 7;
  auto u = [&seed] {
    seed = seed * 6364136223846793005ull + 1442695040888963407ull;
    return static_cast<double>(seed >> 11) * 0x1.0p-53 - 0.5;
  };
  for (int c = 0; c < f.count; ++c)
    s.set_velocity(c, Vec3{u(), u(), u()} * 3.0, Vec3{u(), u(), u()} * 300.0);
  return s;
}

}  // namespace uwb::dem::test
