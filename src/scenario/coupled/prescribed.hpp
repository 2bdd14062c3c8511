#pragma once
// Prescribed (analytic) flow fields and block sets for the verification cases that can be
// computed with the coupling library alone.
#include <cmath>
#include <functional>
#include <vector>

#include "uwblast/coupling/views.hpp"

namespace uwb::scenario::coupled {

struct PrescribedFlow {
  const fluid::Grid* grid;
  std::vector<double> ux, uy, uz, p, rho, mu;
  explicit PrescribedFlow(const fluid::Grid& g, double density = 998, double viscosity = 1e-3)
      : grid(&g),
        ux(g.cells()),
        uy(g.cells()),
        uz(g.cells()),
        p(g.cells()),
        rho(g.cells(), density),
        mu(g.cells(), viscosity) {}
  template <class F>
  void each_cell(F&& f) {
    for (int k = 0; k < grid->nz(); ++k)
      for (int j = 0; j < grid->ny(); ++j)
        for (int i = 0; i < grid->nx(); ++i) f(grid->index(i, j, k), grid->center(i, j, k));
  }
  void set_velocity(const std::function<Vec3(const Vec3&)>& u) {
    each_cell([&](std::size_t c, const Vec3& x) {
      const Vec3 v = u(x);
      ux[c] = v.x, uy[c] = v.y, uz[c] = v.z;
    });
  }
  void set_pressure(const std::function<double(const Vec3&)>& f) {
    each_cell([&](std::size_t c, const Vec3& x) { p[c] = f(x); });
  }
  coupling::FluidView view() const { return {grid, ux, uy, uz, p, rho, mu, {}, {}, {}, {}}; }
};

struct BlockSet {
  std::vector<Vec3> x, v, w;
  std::vector<double> volume, d, m;
  void add(Vec3 pos, double volume_m3, double density, Vec3 vel = {}, Vec3 omega = {}) {
    x.push_back(pos), v.push_back(vel), w.push_back(omega);
    volume.push_back(volume_m3), d.push_back(std::cbrt(6 * volume_m3 / M_PI));
    m.push_back(density * volume_m3);
  }
  coupling::ParticleView view() const { return {x, v, w, volume, d, m}; }
  std::size_t size() const { return x.size(); }
};

/// The study's stack: 11 x 11 x 11 cubes of 10 mm (1e-6 m^3, 2100 kg/m^3) in the cavity
/// x 640-750, y 245-355, z 40-150 mm.
inline BlockSet study_stack() {
  BlockSet b;
  for (int k = 0; k < 11; ++k)
    for (int j = 0; j < 11; ++j)
      for (int i = 0; i < 11; ++i)
        b.add({0.645 + 0.01 * i, 0.25 + 0.01 * j, 0.045 + 0.01 * k}, 1e-6, 2100);
  return b;
}

/// The study's fluid grid around the bench: 20 mm, refined to 10 mm around the cavity.
inline fluid::Grid study_grid_near_bench() {
  return fluid::Grid(fluid::graded_nodes(0.5, 0.9, 0.02, 0.62, 0.78, 0.01),
                     fluid::graded_nodes(0.16, 0.44, 0.02, 0.22, 0.38, 0.01),
                     fluid::graded_nodes(0.0, 0.26, 0.02, 0.02, 0.18, 0.01));
}

}  // namespace uwb::scenario::coupled
