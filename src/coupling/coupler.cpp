#include "uwblast/coupling/coupler.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "uwblast/core/error.hpp"
#include "uwblast/core/parallel_for.hpp"
#include "uwblast/coupling/interpolation.hpp"

namespace uwb::coupling {

CouplingOptions options_for(const std::string& preset_name) {
  CouplingOptions o;
  o.forces = *presets().make(preset_name);
  return o;
}

Coupler::Coupler(const uwb::Grid& grid, std::vector<std::uint8_t> solid, CouplingOptions opt)
    : grid_(&grid), solid_(std::move(solid)), opt_(std::move(opt)) {
  if (!solid_.empty() && solid_.size() != grid.cells())
    throw Error(
        fmt::format("coupling: solid mask has {} cells, the grid {}", solid_.size(), grid.cells()));
  if (!(opt_.kernel.width > 0) || !(opt_.kernel.min_cells >= 0) || !(opt_.kernel.eps_min > 0) ||
      !(opt_.kernel.eps_min < 1))
    throw Error("coupling: kernel width must be > 0, min_cells >= 0 and eps_min in (0, 1)");
  if (!(opt_.forces.added_mass_coefficient >= 0))
    throw Error("coupling: added-mass coefficient must be >= 0");
  // The models are chosen here, once; the exchange only calls them.
  drag_ = drag_laws().make(opt_.forces.drag);
  pressure_ = pressure_forces().make(opt_.forces.pressure);
  lift_ = lift_models().make(opt_.forces.lift);
  torque_ = torque_models().make(opt_.forces.torque);
  kernel_ = fraction_kernels().make(opt_.kernel.shape);
  set_geometry();
  const std::size_t n = grid.cells();
  solid_volume_.assign(n, 0.0), eps_.assign(n, 1.0), eps_prev_.assign(n, 1.0),
      deps_dt_.assign(n, 0.0);
  sx_.assign(n, 0.0), sy_.assign(n, 0.0), sz_.assign(n, 0.0), k_.assign(n, 0.0);
}

void Coupler::set_geometry() {
  const uwb::Grid& g = *grid_;
  inv_volume_.resize(g.cells()), centre_.resize(g.cells());
  parallel_for(g.nx(), g.ny(), g.nz(), [&](int i, int j, int k) {
    const std::size_t c = g.index(i, j, k);
    inv_volume_[c] = 1.0 / g.volume(i, j, k);
    centre_[c] = g.center(i, j, k);
  });
}

void Coupler::regrid(const uwb::Grid& grid, std::vector<std::uint8_t> solid, GridPart part,
                     const CellMove& move) {
  if (!solid.empty() && solid.size() != grid.cells())
    throw Error(
        fmt::format("coupling: solid mask has {} cells, the grid {}", solid.size(), grid.cells()));
  grid_ = &grid, solid_ = std::move(solid);
  set_geometry();
  for (auto* v : {&solid_volume_, &eps_, &eps_prev_, &deps_dt_, &sx_, &sy_, &sz_, &k_})
    *v = move(*v);
  stencils_ = Stencils{};  // cells of the old part: the next update_fraction lists them again
  install_part(std::move(part));
}

void Coupler::update_fraction(const ParticleView& p, double dt) {
  if (part_) classify_blocks(p);
  build_stencils(*grid_, solid_, p.position, p.diameter, *kernel_, opt_.kernel, stencils_,
                 part_ ? std::span<const std::uint8_t>(handled_) : std::span<const std::uint8_t>());
  std::fill(solid_volume_.begin(), solid_volume_.end(), 0.0);
  deposit(stencils_, p.volume, solid_volume_);
  // The ghosts' solid volume from their owners: the stencils gather eps there.
  if (part_ && part_->exchange) part_->exchange(solid_volume_);
  fluid_fraction(*grid_, solid_, solid_volume_, opt_.kernel.eps_min, eps_);
  const bool rate = has_fraction_ && dt > 0;
  const uwb::Grid& g = *grid_;
  parallel_for(g.nx(), g.ny(), g.nz(), [&](int i, int j, int k) {
    const std::size_t c = g.index(i, j, k);
    deps_dt_[c] = rate ? (eps_[c] - eps_prev_[c]) / dt : 0.0;
    eps_prev_[c] = eps_[c];
  });
  has_fraction_ = true;
}

void Coupler::spread(std::size_t p, const Vec3& f) {
  for (std::size_t e = stencils_.offset[p]; e < stencils_.offset[p + 1]; ++e) {
    const std::size_t c = stencils_.cell[e];
    const double w = stencils_.weight[e] * inv_volume_[c];
    sx_[c] += w * f.x, sy_[c] += w * f.y, sz_[c] += w * f.z;
  }
}

bool Coupler::spread_couple(std::size_t p, const Vec3& m) {
  // Forces f_c = w_c (Omega x r_c), r_c from the stencil's weighted centroid: they sum to zero
  // and their moment is J Omega, J = sum_c w_c (|r_c|^2 I - r_c r_c^T); Omega = J^-1 m.
  const std::size_t e0 = stencils_.offset[p], e1 = stencils_.offset[p + 1];
  Vec3 xc;
  for (std::size_t e = e0; e < e1; ++e) xc += stencils_.weight[e] * centre_[stencils_.cell[e]];
  double J[3][3] = {};
  for (std::size_t e = e0; e < e1; ++e) {
    const Vec3 r = centre_[stencils_.cell[e]] - xc;
    const double w = stencils_.weight[e], r2 = norm2(r);
    for (int a = 0; a < 3; ++a)
      for (int b = 0; b < 3; ++b) J[a][b] += w * ((a == b ? r2 : 0.0) - r[a] * r[b]);
  }
  // Cholesky of the symmetric J; a stencil in a line or a point cannot hold a couple.
  const double tr = J[0][0] + J[1][1] + J[2][2];
  double L[3][3] = {};
  for (int a = 0; a < 3; ++a)
    for (int b = 0; b <= a; ++b) {
      double sum = J[a][b];
      for (int c = 0; c < b; ++c) sum -= L[a][c] * L[b][c];
      if (a == b) {
        if (!(sum > 1e-9 * tr)) return false;
        L[a][a] = std::sqrt(sum);
      } else {
        L[a][b] = sum / L[b][b];
      }
    }
  double y[3], om[3];
  for (int a = 0; a < 3; ++a) {
    double sum = m[a];
    for (int c = 0; c < a; ++c) sum -= L[a][c] * y[c];
    y[a] = sum / L[a][a];
  }
  for (int a = 2; a >= 0; --a) {
    double sum = y[a];
    for (int c = a + 1; c < 3; ++c) sum -= L[c][a] * om[c];
    om[a] = sum / L[a][a];
  }
  const Vec3 omega{om[0], om[1], om[2]};
  for (std::size_t e = e0; e < e1; ++e) {
    const std::size_t c = stencils_.cell[e];
    const Vec3 f = (stencils_.weight[e] * inv_volume_[c]) * cross(omega, centre_[c] - xc);
    sx_[c] += f.x, sy_[c] += f.y, sz_[c] += f.z;
  }
  return true;
}

namespace {
// Below this many blocks the per-block loops run on one thread (the thread start costs more).
constexpr long long kParallelMinBlocks = 64;

Vec3 kernel_velocity(const Stencils& s, std::size_t p, const FluidView& f) {
  return {gather(s, p, f.ux), gather(s, p, f.uy), gather(s, p, f.uz)};
}

// Sum over the owned cells of (S - K u) V, exact.
std::array<ExactSum, 3> fluid_force_total(const Coupler& c, const FluidView& f) {
  const uwb::Grid& g = c.grid();
  std::array<ExactSum, 3> sum;
  for (int k = 0; k < g.nz(); ++k)
    for (int j = 0; j < g.ny(); ++j)
      for (int i = 0; i < g.nx(); ++i) {
        const std::size_t n = g.index(i, j, k);
        if (!c.owns_cell(i, j, k)) continue;
        if (c.drag_k()[n] == 0 && c.sx()[n] == 0 && c.sy()[n] == 0 && c.sz()[n] == 0) continue;
        const double v = g.volume(i, j, k);
        const Vec3 r = v * (Vec3{c.sx()[n], c.sy()[n], c.sz()[n]} - c.drag_k()[n] * f.velocity(n));
        for (int d = 0; d < 3; ++d) sum[d].add(r[d]);
      }
  return sum;
}
}  // namespace

ExchangeTotals exchange_totals(const std::vector<double>& v) {
  ExchangeTotals t;
  std::size_t i = 0;
  for (Vec3* x : {&t.on_blocks, &t.on_fluid, &t.exchanged, &t.drag, &t.pressure, &t.lift,
                  &t.added_mass, &t.torque})
    *x = {v.at(i), v.at(i + 1), v.at(i + 2)}, i += 3;
  t.magnitude = v.at(i), t.unheld_torque = v.at(i + 1);
  return t;
}

void Coupler::reset_forces(const ParticleView& p, bool accel) {
  const std::size_t n = p.size();
  auto& F = forces_;
  if (accel) {  // what the DEM held over the interval that just ended
    prev_total_.resize(n);
    for (std::size_t b = 0; b < n; ++b)
      prev_total_[b] = p.applied_force.empty() ? F.total(b) : p.applied_force[b];
  }
  for (auto* v : {&F.drag, &F.pressure, &F.lift, &F.added_mass, &F.torque, &F.slip})
    v->assign(n, Vec3{});
  F.beta.assign(n, 0.0), F.eps.assign(n, 1.0), F.re.assign(n, 0.0);
  am_explicit_.assign(n, Vec3{}), am_alpha_.assign(n, 0.0), am_inertia_.assign(n, 0.0);
  u_kernel_.assign(n, Vec3{});
  v_block_.assign(p.velocity.begin(), p.velocity.end());
}

bool Coupler::block_force(std::size_t b, const ParticleView& p, const FluidView& f, bool accel,
                          double dt) {
  auto& F = forces_;
  const ForceOptions& fo = opt_.forces;
  const FlowSample s = sample(f, p.position[b]);
  const double d = p.diameter[b], V = p.volume[b];
  const Vec3 v = p.velocity[b];
  // Drag sees the kernel average of the fluid velocity, the same weights the reaction uses.
  const Vec3 u = kernel_velocity(stencils_, b, f);
  u_kernel_[b] = u;
  const double eps = gather(stencils_, b, eps_);
  const Vec3 w = u - v;
  if (!(s.rho > 0) || !(s.mu > 0)) return false;
  const double w0 = fo.joint_aperture;
  DragInput in{d, V, s.rho, s.mu, eps, w};
  if (w0 > 0) in.eps_raw = 1 - gather(stencils_, b, solid_share_);
  const double beta = std::max(drag_->beta(in), joint_beta(in, w0));
  F.beta[b] = beta, F.eps[b] = eps, F.slip[b] = w;
  F.re[b] = s.rho * d * norm(w) / s.mu;
  F.drag[b] = beta * w;
  F.pressure[b] = pressure_->force(s, V, fo.gravity);
  const RotationInput rot{d, s.rho, s.mu, w, 0.5 * s.vorticity() - p.omega[b]};
  F.lift[b] = lift_->force(rot);
  F.torque[b] = torque_->torque(rot);
  if (fo.added_mass && accel) {
    // m_eff a = F_other + F_fluid + m_a Du/Dt, so the added-mass force m_a (Du/Dt - a) is
    // alpha (m Du/Dt - F_other - F_fluid), alpha = m_a / m_eff < 1 whatever the densities
    // (the explicit m_a (Du/Dt - a_previous) has the gain m_a / m, above 1 for light blocks).
    // F_other (contacts, gravity) = the last interval's, m dv/dt - the force applied then.
    // The drag and the local fluid acceleration du/dt (kernel average over the coming fluid
    // step) are taken with the new fluid velocity in finish(); (u . grad) u is explicit.
    // No history at the first exchange: no added mass (the blocks are taken to be at rest).
    const double m = p.mass[b], m_a = fo.added_mass_coefficient * s.rho * V;
    const double alpha = m_a / (m + m_a);
    const Vec3 f_other = m * (v - prev_v_block_[b]) / dt - prev_total_[b];
    am_alpha_[b] = alpha;
    am_inertia_[b] = alpha * m / dt;
    am_explicit_[b] = alpha * (m * times(s.grad_u, s.u) - f_other - F.pressure[b] - F.lift[b]);
    F.added_mass[b] = am_explicit_[b] - alpha * F.drag[b];
  }
  for (const Vec3& q : {F.drag[b], F.pressure[b], F.lift[b], F.added_mass[b], F.torque[b]})
    if (!std::isfinite(q.x) || !std::isfinite(q.y) || !std::isfinite(q.z)) return false;
  return true;
}

void Coupler::spread_reactions(const FluidView& f) {
  // Serial over blocks in a fixed order: the sums into the cells are deterministic. Implicit
  // in the fluid (K): the drag with (1 - alpha) beta (the added mass takes alpha of it) and
  // the added mass's local fluid acceleration, which per cell is the inertia
  // -I w (u_new - u) / V_cell (I = alpha m / dt): K gets I w / V, S gets I w u / V. Taken
  // explicitly, that part feeds the fluid's own acceleration back with the gain
  // C_a (1 - eps_unclipped) (m / m_eff) / eps, about 1 in the dense stack, and blew up.
  const auto& F = forces_;
  for (std::size_t b = 0; b < F.beta.size(); ++b) {
    if (!handles(b)) continue;
    const double beta = F.beta[b] * (1 - am_alpha_[b]), inertia = am_inertia_[b];
    const Vec3 explicit_part =
        F.lift[b] + am_explicit_[b] + (opt_.pressure_reaction ? F.pressure[b] : Vec3{});
    spread(b, beta * v_block_[b] - explicit_part);
    // The viscous torque's reaction: a couple (no net force) of moment -T on the stencil.
    if (norm2(F.torque[b]) > 0 && !spread_couple(b, -1.0 * F.torque[b]) && owns(b))
      unheld_torque_.add(norm(F.torque[b]));
    for (std::size_t e = stencils_.offset[b]; e < stencils_.offset[b + 1]; ++e) {
      const std::size_t c = stencils_.cell[e];
      const double w = stencils_.weight[e] * inv_volume_[c];
      k_[c] += (beta + inertia) * w;
      if (inertia > 0)
        sx_[c] += inertia * w * f.ux[c], sy_[c] += inertia * w * f.uy[c],
            sz_[c] += inertia * w * f.uz[c];
    }
  }
}

void Coupler::exchange(const ParticleView& p, const FluidView& f, double dt) {
  const std::size_t n = p.size();
  if (!has_fraction_ || stencils_.blocks() != n)
    throw Error("coupling: exchange() needs update_fraction() with the same blocks first");
  if (f.grid != grid_) throw Error("coupling: the flow fields are on another grid");
  const uwb::Grid& g = *grid_;
  parallel_for(g.nx(), g.ny(), g.nz(), [&](int i, int j, int k) {
    const std::size_t c = g.index(i, j, k);
    sx_[c] = 0.0, sy_[c] = 0.0, sz_[c] = 0.0, k_[c] = 0.0;
  });
  const bool accel = has_prev_ && dt > 0 && prev_v_block_.size() == n;
  reset_forces(p, accel);
  if (opt_.forces.joint_aperture > 0) {
    solid_share_.resize(g.cells());
    parallel_for(g.nx(), g.ny(), g.nz(), [&](int i, int j, int k) {
      const std::size_t c = g.index(i, j, k);
      solid_share_[c] = solid_volume_[c] * inv_volume_[c];
    });
  }
  unheld_torque_ = ExactSum();
  dt_ = accel ? dt : 0.0;
  // Each block writes only its own entries: any thread count gives the same forces.
  std::vector<std::uint8_t> ok(n, 1);
  const long long nb = static_cast<long long>(n);
#pragma omp parallel for schedule(static) if (nb >= kParallelMinBlocks)
  for (long long b = 0; b < nb; ++b)
    ok[b] = !handles(std::size_t(b)) || block_force(std::size_t(b), p, f, accel, dt);
  for (std::size_t b = 0; b < n; ++b) {
    if (ok[b]) continue;
    const FlowSample s = sample(f, p.position[b]);
    if (!(s.rho > 0) || !(s.mu > 0))
      throw Error(
          fmt::format("coupling: block {} sees fluid density {} and viscosity {}", b, s.rho, s.mu));
    throw Error(fmt::format("coupling: non-finite fluid force on block {} at ({}, {}, {})", b,
                            p.position[b].x, p.position[b].y, p.position[b].z));
  }
  if (opt_.two_way) spread_reactions(f);
  prev_v_block_ = v_block_;
  has_prev_ = true;
  finish(f);
}

void Coupler::finish(const FluidView& f_new, double dt_taken) {
  auto& F = forces_;
  // Two-way, the fluid took the added inertia with the exchange's dt: the same here keeps the
  // balance exact. One-way, the fluid step actually taken gives the fluid acceleration.
  const double scale = (opt_.two_way || !(dt_taken > 0) || !(dt_ > 0)) ? 1.0 : dt_ / dt_taken;
  const long long nb = static_cast<long long>(F.beta.size());
#pragma omp parallel for schedule(static) if (nb >= kParallelMinBlocks)
  for (long long i = 0; i < nb; ++i) {
    const std::size_t b = std::size_t(i);
    if (!handles(b)) continue;
    const Vec3 u_new = kernel_velocity(stencils_, b, f_new);
    F.slip[b] = u_new - v_block_[b];
    F.drag[b] = F.beta[b] * F.slip[b];
    if (opt_.forces.added_mass)
      F.added_mass[b] = am_explicit_[b] - am_alpha_[b] * F.drag[b] +
                        scale * am_inertia_[b] * (u_new - u_kernel_[b]);
  }
  // Exact sums over this rank's blocks and cells (total_sums(): the ranks reduce them).
  enum { kOnBlocks, kOnFluid, kExchanged, kDrag, kPressure, kLift, kAddedMass, kTorque };
  std::vector<ExactSum> s(3 * 8 + 2);
  auto add = [&](int part, const Vec3& v) {
    for (int d = 0; d < 3; ++d) s[3 * part + d].add(v[d]);
  };
  for (std::size_t b = 0; b < F.beta.size(); ++b) {
    if (!owns(b)) continue;
    add(kDrag, F.drag[b]), add(kPressure, F.pressure[b]), add(kLift, F.lift[b]);
    add(kAddedMass, F.added_mass[b]), add(kTorque, F.torque[b]);
    s[3 * 8].add(norm(F.total(b)));
  }
  for (int d = 0; d < 3; ++d) {
    for (int part : {kDrag, kPressure, kLift, kAddedMass})
      s[3 * kOnBlocks + d].add(s[3 * part + d]);
    if (!opt_.two_way) continue;
    for (int part : {kDrag, kLift, kAddedMass}) s[3 * kExchanged + d].add(s[3 * part + d]);
    if (opt_.pressure_reaction) s[3 * kExchanged + d].add(s[3 * kPressure + d]);
  }
  if (opt_.two_way) {
    const auto on_fluid = fluid_force_total(*this, f_new);
    for (int d = 0; d < 3; ++d) s[3 * kOnFluid + d] = on_fluid[d];
  }
  s[3 * 8 + 1] = unheld_torque_;
  total_sums_ = s;
  std::vector<double> v;
  for (const ExactSum& x : s) v.push_back(x.value());
  totals_ = exchange_totals(v);
}

}  // namespace uwb::coupling
