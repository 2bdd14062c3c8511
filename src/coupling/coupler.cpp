#include "uwblast/coupling/coupler.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "uwblast/core/error.hpp"
#include "uwblast/coupling/interpolation.hpp"

namespace uwb::coupling {

CouplingOptions options_for(const std::string& preset_name) {
  CouplingOptions o;
  o.forces = preset(preset_name);
  return o;
}

Coupler::Coupler(const fluid::Grid& grid, std::vector<std::uint8_t> solid, CouplingOptions opt)
    : grid_(&grid), solid_(std::move(solid)), opt_(std::move(opt)) {
  validate(opt_.forces);
  if (!solid_.empty() && solid_.size() != grid.cells())
    throw Error(
        fmt::format("coupling: solid mask has {} cells, the grid {}", solid_.size(), grid.cells()));
  if (!(opt_.kernel.width > 0) || !(opt_.kernel.min_cells >= 0) || !(opt_.kernel.eps_min > 0) ||
      !(opt_.kernel.eps_min < 1))
    throw Error("coupling: kernel width must be > 0, min_cells >= 0 and eps_min in (0, 1)");
  drag_ = make_drag(opt_.forces.drag);
  lift_ = make_lift(opt_.forces.lift);
  torque_ = make_torque(opt_.forces.torque);
  const std::size_t n = grid.cells();
  inv_volume_.resize(n);
  for (int k = 0; k < grid.nz(); ++k)
    for (int j = 0; j < grid.ny(); ++j)
      for (int i = 0; i < grid.nx(); ++i)
        inv_volume_[grid.index(i, j, k)] = 1.0 / grid.volume(i, j, k);
  solid_volume_.assign(n, 0.0), eps_.assign(n, 1.0), eps_prev_.assign(n, 1.0),
      deps_dt_.assign(n, 0.0);
  sx_.assign(n, 0.0), sy_.assign(n, 0.0), sz_.assign(n, 0.0), k_.assign(n, 0.0);
}

void Coupler::update_fraction(const ParticleView& p, double dt) {
  build_stencils(*grid_, solid_, p.position, p.diameter, opt_.kernel, stencils_);
  std::fill(solid_volume_.begin(), solid_volume_.end(), 0.0);
  deposit(stencils_, p.volume, solid_volume_);
  fluid_fraction(*grid_, solid_, solid_volume_, opt_.kernel.eps_min, eps_);
  const bool rate = has_fraction_ && dt > 0;
  for (std::size_t c = 0; c < eps_.size(); ++c) {
    deps_dt_[c] = rate ? (eps_[c] - eps_prev_[c]) / dt : 0.0;
    eps_prev_[c] = eps_[c];
  }
  has_fraction_ = true;
}

void Coupler::spread(std::size_t p, const Vec3& f) {
  for (std::size_t e = stencils_.offset[p]; e < stencils_.offset[p + 1]; ++e) {
    const std::size_t c = stencils_.cell[e];
    const double w = stencils_.weight[e] * inv_volume_[c];
    sx_[c] += w * f.x, sy_[c] += w * f.y, sz_[c] += w * f.z;
  }
}

namespace {
Vec3 kernel_velocity(const Stencils& s, std::size_t p, const FluidView& f) {
  return {gather(s, p, f.ux), gather(s, p, f.uy), gather(s, p, f.uz)};
}

Vec3 fluid_force_total(const Coupler& c, const FluidView& f) {
  // Sum over cells of (S - K u) V in a fixed order.
  const fluid::Grid& g = c.grid();
  Vec3 sum;
  for (int k = 0; k < g.nz(); ++k)
    for (int j = 0; j < g.ny(); ++j)
      for (int i = 0; i < g.nx(); ++i) {
        const std::size_t n = g.index(i, j, k);
        if (c.drag_k()[n] == 0 && c.sx()[n] == 0 && c.sy()[n] == 0 && c.sz()[n] == 0) continue;
        const double v = g.volume(i, j, k);
        sum += v * (Vec3{c.sx()[n], c.sy()[n], c.sz()[n]} - c.drag_k()[n] * f.velocity(n));
      }
  return sum;
}
}  // namespace

void Coupler::exchange(const ParticleView& p, const FluidView& f, double dt) {
  const std::size_t n = p.size();
  if (!has_fraction_ || stencils_.blocks() != n)
    throw Error("coupling: exchange() needs update_fraction() with the same blocks first");
  if (f.grid != grid_) throw Error("coupling: the flow fields are on another grid");
  std::fill(sx_.begin(), sx_.end(), 0.0), std::fill(sy_.begin(), sy_.end(), 0.0);
  std::fill(sz_.begin(), sz_.end(), 0.0), std::fill(k_.begin(), k_.end(), 0.0);
  auto& F = forces_;
  for (auto* v : {&F.drag, &F.pressure, &F.lift, &F.added_mass, &F.torque, &F.slip})
    v->assign(n, Vec3{});
  F.beta.assign(n, 0.0), F.eps.assign(n, 1.0), F.re.assign(n, 0.0);
  v_block_.assign(p.velocity.begin(), p.velocity.end());
  const bool accel = has_prev_ && dt > 0 && prev_v_block_.size() == n;
  std::vector<Vec3> u_sample(n);
  const ForceOptions& fo = opt_.forces;

  for (std::size_t b = 0; b < n; ++b) {
    const FlowSample s = sample(f, p.position[b]);
    u_sample[b] = s.u;
    const double d = p.diameter[b], V = p.volume[b];
    const Vec3 v = p.velocity[b];
    // Drag sees the kernel average of the fluid velocity, the same weights the reaction uses.
    const Vec3 u = kernel_velocity(stencils_, b, f);
    const double eps = gather(stencils_, b, eps_);
    const Vec3 w = u - v;
    if (!(s.rho > 0) || !(s.mu > 0))
      throw Error(
          fmt::format("coupling: block {} sees fluid density {} and viscosity {}", b, s.rho, s.mu));
    const double beta = drag_->beta({d, V, s.rho, s.mu, eps, w});
    F.beta[b] = beta, F.eps[b] = eps, F.slip[b] = w;
    F.re[b] = s.rho * d * norm(w) / s.mu;
    F.drag[b] = beta * w;
    if (fo.pressure == "buoyancy")
      F.pressure[b] = -s.rho * V * fo.gravity;  // Eq. 4
    else if (fo.pressure == "pressure_gradient")
      F.pressure[b] = -V * s.grad_p;
    const RotationInput rot{d, s.rho, s.mu, w, 0.5 * s.vorticity() - p.omega[b]};
    F.lift[b] = lift_->force(rot);
    F.torque[b] = torque_->torque(rot);
    if (fo.added_mass && accel) {
      // Fluid acceleration at the block: the change seen along the block's path plus the
      // convective part of the slip, Du/Dt = d_p u/dt + ((u - v) . grad) u.
      const Vec3 dudt = (s.u - prev_u_fluid_[b]) / dt + times(s.grad_u, s.u - v);
      const Vec3 dvdt = (v - prev_v_block_[b]) / dt;
      F.added_mass[b] = fo.added_mass_coefficient * s.rho * V * (dudt - dvdt);
    }
    for (const Vec3& q : {F.drag[b], F.pressure[b], F.lift[b], F.added_mass[b], F.torque[b]})
      if (!std::isfinite(q.x) || !std::isfinite(q.y) || !std::isfinite(q.z))
        throw Error(fmt::format("coupling: non-finite fluid force on block {} at ({}, {}, {})", b,
                                p.position[b].x, p.position[b].y, p.position[b].z));
  }
  if (opt_.two_way) {
    // Serial over blocks in a fixed order: the sums into the cells are deterministic.
    for (std::size_t b = 0; b < n; ++b) {
      const Vec3 explicit_part =
          F.lift[b] + F.added_mass[b] + (opt_.pressure_reaction ? F.pressure[b] : Vec3{});
      spread(b, F.beta[b] * v_block_[b] - explicit_part);
      for (std::size_t e = stencils_.offset[b]; e < stencils_.offset[b + 1]; ++e)
        k_[stencils_.cell[e]] += F.beta[b] * stencils_.weight[e] * inv_volume_[stencils_.cell[e]];
    }
  }
  prev_v_block_ = v_block_;
  prev_u_fluid_ = std::move(u_sample);
  has_prev_ = true;
  finish(f);
}

void Coupler::finish(const FluidView& f_new) {
  auto& F = forces_;
  ExchangeTotals t;
  for (std::size_t b = 0; b < F.beta.size(); ++b) {
    F.slip[b] = kernel_velocity(stencils_, b, f_new) - v_block_[b];
    F.drag[b] = F.beta[b] * F.slip[b];
    t.drag += F.drag[b], t.pressure += F.pressure[b], t.lift += F.lift[b];
    t.added_mass += F.added_mass[b];
    t.magnitude += norm(F.total(b));
  }
  t.on_blocks = t.drag + t.pressure + t.lift + t.added_mass;
  t.exchanged =
      opt_.two_way ? (opt_.pressure_reaction ? t.on_blocks : t.on_blocks - t.pressure) : Vec3{};
  t.on_fluid = opt_.two_way ? fluid_force_total(*this, f_new) : Vec3{};
  totals_ = t;
}

}  // namespace uwb::coupling
