// The DEM system: building, the time step's outline, the step size and the contact time.
#include "uwblast/dem/system.hpp"

#include <fmt/format.h>
#include <algorithm>
#include <cmath>
#include <limits>

#include "contact_law.hpp"
#include "distribution.hpp"
#include "uwblast/core/error.hpp"
#include "uwblast/core/log.hpp"
#include "uwblast/dem/fill.hpp"

namespace uwb::dem {

System::System(Params p)
    : params_(std::move(p)),
      laws_(std::make_shared<law::LawSet>(law::LawSet::from(params_.model))) {
  if (!(params_.skin > 0)) throw Error("DEM: the Verlet skin must be > 0");
}

int System::add_material(Material m) {
  dirty_ = true;
  return materials_.add(std::move(m));
}

void System::set_interaction(int a, int b, Interaction i) {
  materials_.set_interaction(a, b, i);
  dirty_ = true;
}

int System::add_template(Template t) {
  return templates_.add(std::move(t), static_cast<int>(materials_.size()));
}

int System::add_clump(int ti, Vec3 x, Quat q, Vec3 v, Vec3 w, int tag) {
  const int c = dem::add_clump(cl_, sp_, templates_, ti, x, q, v, w, tag);
  sleep_.add(bounding_radius(templates_.templates[ti]));
  blocks_.add_clump(c, templates_.templates[ti], templates_.principal[ti]);
  dirty_ = true;
  return c;
}

int System::add_wall(Wall w) {
  dirty_ = true;
  return walls_.add(std::move(w), static_cast<int>(materials_.size()));
}

Wall& System::wall(int i) {
  dirty_ = true;  // the geometry may change: rebuild the wall lists and wake the sleepers
  wake_all();
  return walls_.walls.at(i);
}

void System::set_velocity(int c, Vec3 v, Vec3 w) {
  sleep_.wake_clump(c);
  const double before = initialized_ ? energies().total() : 0;
  cl_.vel[c] = v;
  cl_.omega[c] = w;
  cl_.ang_mom[c] = cl_.angular_momentum_of(c, w);
  if (initialized_) energy0_ += energies().total() - before;  // not a loss: keep the budget
}

void System::set_position(int c, Vec3 x, Quat q) {
  sleep_.wake_clump(c);
  cl_.pos[c] = x;
  q = normalized(q);
  cl_.quat_out[c] = q;
  cl_.quat[c] = normalized(q * conj(templates_.principal[cl_.tmpl[c]]));
  dirty_ = true;
}

std::vector<double> System::volume() const {
  std::vector<double> v(num_clumps());
  for (std::size_t c = 0; c < v.size(); ++c) v[c] = templates()[cl_.tmpl[c]].volume;
  return v;
}

std::vector<double> System::equivalent_diameter() const {
  std::vector<double> v(num_clumps());
  for (std::size_t c = 0; c < v.size(); ++c) v[c] = templates()[cl_.tmpl[c]].equivalent_diameter();
  return v;
}

double System::rayleigh_time() const {
  double tr = 1e300;
  std::vector<char> used(templates().size(), 0);
  for (int t : cl_.tmpl) used[t] = 1;
  for (std::size_t t = 0; t < templates().size(); ++t) {
    if (!used[t]) continue;
    const double rho = templates()[t].mass / templates()[t].volume;
    auto rayleigh = [&](double radius, int material) {
      const Material& m = materials_.materials[material];
      const double g = m.youngs_modulus / (2 * (1 + m.poisson_ratio));
      tr = std::min(tr, M_PI * radius * std::sqrt(rho / g) / (0.1631 * m.poisson_ratio + 0.8766));
    };
    for (auto& s : templates()[t].spheres) rayleigh(s.radius, s.material);
    // A block: the size of the body that carries the surface wave, its smallest half-edge.
    if (const auto& b = templates()[t].box)
      rayleigh(std::min({b->half_edges.x, b->half_edges.y, b->half_edges.z}), b->material);
  }
  return tr;
}

double System::dt() const {
  if (initialized_) return dt_;
  return params_.dt > 0 ? params_.dt : params_.rayleigh_fraction * rayleigh_time();
}

void System::set_dt(double dt) {
  if (!(dt > 0)) throw Error(fmt::format("DEM: time step {} s must be > 0", dt));
  prepare();
  dt_ = dt;
  log::info("DEM time step now {:.3g} s = {:.1f} % of the Rayleigh time {:.3g} s", dt,
            100 * dt / rayleigh_time(), rayleigh_time());
}

double System::contact_time(double v) const {
  if (!(v > 0)) return std::numeric_limits<double>::infinity();
  const std::size_t nm = materials_.size();
  std::vector<char> used_mat(nm, 0), wall_mat(nm, 0);
  double r_max = 0, m_min = 1e300;  // t_c shrinks with R* and grows with m*
  for (int t : cl_.tmpl) {
    const Template& tp = templates()[t];
    // A block's stiffest impact is flat: 4 corner points of R* = the rounding's, each carrying
    // a quarter of the mass (docs/theory.md).
    m_min = std::min(m_min, tp.box ? 0.25 * tp.mass : tp.mass);
    if (tp.box) used_mat[tp.box->material] = 1, r_max = std::max(r_max, tp.box->rounding);
    for (auto& s : tp.spheres) used_mat[s.material] = 1, r_max = std::max(r_max, s.radius);
  }
  for (auto& w : walls()) wall_mat[w.material] = 1;
  double tc = std::numeric_limits<double>::infinity();
  std::visit(
      [&](const auto& normal) {
        for (std::size_t a = 0; a < nm; ++a) {
          if (!used_mat[a]) continue;
          for (std::size_t b = 0; b < nm; ++b) {
            if (!used_mat[b] && !wall_mat[b]) continue;
            const PairCoef c =
                law::pair_constants(*laws_, materials_.materials[a], materials_.materials[b],
                                    materials_.interaction(a, b));
            if (used_mat[b]) tc = std::min(tc, normal.contact_time(c, 0.5 * r_max, 0.5 * m_min, v));
            if (wall_mat[b]) tc = std::min(tc, normal.contact_time(c, r_max, m_min, v));
          }
        }
      },
      laws_->normal);
  return tc;
}

void System::log_dt() const {
  const double tr = rayleigh_time();
  if (params_.dt > 0 && params_.dt > 0.3 * tr)
    log::warn(
        "DEM time step {:.3g} s is {:.0f} % of the Rayleigh time {:.3g} s (above 30 %: contacts "
        "may be unstable)",
        params_.dt, 100 * params_.dt / tr, tr);
  else
    log::info("DEM time step {:.3g} s = {:.1f} % of the Rayleigh time {:.3g} s", dt_,
              100 * dt_ / tr, tr);
}

void System::check_sleeping() const {
  if (!sleeping()) return;
  bool moving_wall = false;
  for (auto& w : walls()) moving_wall |= norm(w.velocity) > 0;
  if (moving_wall || !body_accels_.empty())
    throw Error(
        "DEM: sleeping clumps (sleep_speed > 0) cannot be used with moving walls or extra body "
        "accelerations: nothing would wake the clumps they push");
  if (!(params_.sleep_time >= 0) || !(params_.wake_force > 0))
    throw Error("DEM: sleeping needs sleep_time >= 0 and wake_force > 0");
}

void System::initialize() {
  if (cl_.size() == 0) throw Error("DEM: no clumps");
  if (blocks_.size() > 0 && blocks_.size() < cl_.size())
    throw Error(
        "DEM: sphere clumps and flat-faced blocks in one system: their mutual contact is not "
        "modelled (use one block shape per case)");
  if (!initialized_) {
    dt_ = dt();
    log_dt();
  }
  const std::size_t nm = materials_.size();
  materials_.coefs.assign(nm * nm, {});
  for (std::size_t a = 0; a < nm; ++a)
    for (std::size_t b = 0; b < nm; ++b)
      materials_.coefs[a * nm + b] = law::pair_constants(
          *laws_, materials_.materials[a], materials_.materials[b], materials_.interaction(a, b));
  check_sleeping();
  walls_.build_slots();
  const std::size_t n_hist = walls_.slots.size() * num_spheres();
  if (contacts_.walls.shear.size() != n_hist)  // keep the history over a re-init
    contacts_.walls.shear.assign(n_hist, Vec3{});
  walls_.set_active(time_);
  sp_.f.assign(num_spheres(), {});
  sp_.t.assign(num_spheres(), {});
  sp_.x_build.assign(num_spheres(), Vec3{});
  update_spheres(cl_, sp_);
  blocks_.update_boxes(cl_);
  rebuild();
  const double dt_save = dt_;
  dt_ = 0;  // forces at the start without adding a step of tangential displacement
  sleep_.list_awake(sleeping(), owned_mask());
  compute_forces();
  dt_ = dt_save;
  update_omega(cl_, templates_);
  if (!initialized_) energy0_ = energies().total();
  initialized_ = true;
  dirty_ = false;
}

int System::first_lost_clump() const {
  const Vec3 lo = params_.bounds_lo, hi = params_.bounds_hi;
  for (std::size_t c = 0; c < num_clumps(); ++c) {
    if (!owns(static_cast<int>(c))) continue;
    const Vec3 x = cl_.pos[c], v = cl_.vel[c];
    if (!std::isfinite(x.x + x.y + x.z + v.x + v.y + v.z) || x.x < lo.x || x.y < lo.y ||
        x.z < lo.z || x.x > hi.x || x.y > hi.y || x.z > hi.z)
      return static_cast<int>(c);
  }
  return -1;
}

void System::fail(int bad) const {
  const Vec3 x = cl_.pos[bad], v = cl_.vel[bad];
  const bool finite = std::isfinite(x.x + x.y + x.z + v.x + v.y + v.z);
  throw Error(fmt::format(
      "DEM: clump {} (tag {}) at t = {:.6g} s (step {}) has position ({:.4g}, {:.4g}, {:.4g}) m, "
      "velocity ({:.4g}, {:.4g}, {:.4g}) m/s: {}. Likely the time step is too large (dem.dt = "
      "{:.3g} s is {:.0f} % of the Rayleigh time; keep it below 30 %), else an overlapping start "
      "or a missing wall",
      bad, cl_.tag[bad], time_, steps_, x.x, x.y, x.z, v.x, v.y, v.z,
      finite ? "it left the DEM bounds" : "not finite", dt_, 100 * dt_ / rayleigh_time()));
}

void System::step() {
  prepare();
  // A wall that switches during this step wakes the sleepers before it starts, so that they
  // take the whole step.
  const bool switched = walls_.switches_at(time_ + dt_);
  if (switched) wake_all();
  sleep_.list_awake(sleeping(), owned_mask());  // the clumps this step integrates
  const double m2 = first_half(dt_);
  time_ += dt_;
  walls_.set_active(time_);
  if (ranks_) refresh_ghosts();
  const double half = 0.5 * params_.skin;
  bool block_moved = false;
  if (blocks_.size() > 0) {
    blocks_.update_boxes(cl_);
    block_moved = blocks_.max_motion(owned_mask()) > half;  // by translation and rotation
  }
  const bool moved = switched || m2 > half * half || block_moved ||
                     walls_.max_speed * (time_ - walls_.build_time) > half;
  if (rank_flag(moved || (ranks_ && ranks_->repartition))) rebuild();
  compute_forces();
  const int bad = first_bad_clump(second_half(dt_));
  ++steps_;
  if (bad >= 0) fail(bad);
}

void System::advance(long long n) {
  for (long long i = 0; i < n; ++i) step();
}

}  // namespace uwb::dem
