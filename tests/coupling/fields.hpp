#pragma once
// Synthetic flow fields for the coupling tests: a FluidView over owned vectors.
#include <functional>
#include <vector>

#include "uwblast/coupling/views.hpp"

namespace uwb::coupling::test {

struct Fields {
  const fluid::Grid* grid;
  std::vector<double> ux, uy, uz, p, rho, mu;
  std::vector<std::uint8_t> solid;
  explicit Fields(const fluid::Grid& g, double density = 998, double viscosity = 1e-3)
      : grid(&g),
        ux(g.cells()),
        uy(g.cells()),
        uz(g.cells()),
        p(g.cells()),
        rho(g.cells(), density),
        mu(g.cells(), viscosity) {}
  void set_velocity(const std::function<Vec3(const Vec3&)>& u) {
    for (int k = 0; k < grid->nz(); ++k)
      for (int j = 0; j < grid->ny(); ++j)
        for (int i = 0; i < grid->nx(); ++i) {
          const Vec3 v = u(grid->center(i, j, k));
          const auto c = grid->index(i, j, k);
          ux[c] = v.x, uy[c] = v.y, uz[c] = v.z;
        }
  }
  void set_pressure(const std::function<double(const Vec3&)>& f) {
    for (int k = 0; k < grid->nz(); ++k)
      for (int j = 0; j < grid->ny(); ++j)
        for (int i = 0; i < grid->nx(); ++i) p[grid->index(i, j, k)] = f(grid->center(i, j, k));
  }
  FluidView view() const { return {grid, ux, uy, uz, p, rho, mu, solid, {}, {}, {}}; }
};

/// Blocks as owned vectors with a ParticleView.
struct Blocks {
  std::vector<Vec3> x, v, w;
  std::vector<double> volume, d, m;
  void add(Vec3 pos, double diameter, double density, Vec3 vel = {}, Vec3 omega = {}) {
    x.push_back(pos), v.push_back(vel), w.push_back(omega);
    const double vol = M_PI / 6 * diameter * diameter * diameter;
    volume.push_back(vol), d.push_back(diameter), m.push_back(density * vol);
  }
  ParticleView view() const { return {x, v, w, volume, d, m}; }
};

}  // namespace uwb::coupling::test
