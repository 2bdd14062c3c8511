// The DEM system: building, the time step (velocity Verlet for translation, a symplectic
// splitting of the free rigid body for rotation) and the energy budget.
#include "uwblast/dem/system.hpp"

#include <fmt/format.h>
#include <omp.h>
#include <Eigen/Dense>
#include <cmath>
#include <limits>

#include "uwblast/core/error.hpp"
#include "uwblast/core/log.hpp"
#include "uwblast/dem/fill.hpp"
#include "walls.hpp"

namespace uwb::dem {
namespace {

/// exp of a pure quaternion (0, phi/2): the rotation by |phi| about phi. A Taylor series for the
/// small angles of a DEM step (error below 1e-17 there), sin/cos otherwise; also returns
/// cos and sin of the half angle for callers that rotate vectors too.
inline Quat quat_exp(const Vec3& phi, double& c, double& s_over_a) {
  const double a2 = 0.25 * norm2(phi);  // (|phi|/2)^2
  if (a2 < 1e-4) {
    // Multiplications by the reciprocal constants: a division costs ~10x a multiply here.
    constexpr double k2 = 1.0 / 2, k12 = 1.0 / 12, k30 = 1.0 / 30, k56 = 1.0 / 56;
    constexpr double k6 = 1.0 / 6, k20 = 1.0 / 20, k42 = 1.0 / 42, k72 = 1.0 / 72;
    c = 1 - a2 * k2 * (1 - a2 * k12 * (1 - a2 * k30 * (1 - a2 * k56)));
    s_over_a = 1 - a2 * k6 * (1 - a2 * k20 * (1 - a2 * k42 * (1 - a2 * k72)));
  } else {
    const double a = std::sqrt(a2);
    c = std::cos(a);
    s_over_a = std::sin(a) / a;
  }
  const double k = 0.5 * s_over_a;
  return {c, phi.x * k, phi.y * k, phi.z * k};
}

/// Rotation by angle a about body axis k: q <- q * exp(a e_k); L (body) rotated by -a about e_k.
inline void rotate_about_axis(int k, double a, Quat& q, Vec3& L) {
  Vec3 phi;
  phi[k] = a;
  double c, soa;
  const Quat r = quat_exp(phi, c, soa);
  q = q * r;
  const double s = soa * 0.5 * a;  // sin(a/2)
  const double ca = c * c - s * s, sa = 2 * s * c;
  const int i = (k + 1) % 3, j = (k + 2) % 3;
  const double li = L[i], lj = L[j];
  L[i] = ca * li + sa * lj;
  L[j] = -sa * li + ca * lj;
}

Quat quat_from_matrix(const Eigen::Matrix3d& m) {
  Eigen::Quaterniond e(m);
  e.normalize();
  return {e.w(), e.x(), e.y(), e.z()};
}

}  // namespace

System::System(Params p) : params_(std::move(p)) {
  if (!(params_.skin > 0)) throw Error("DEM: the Verlet skin must be > 0");
}

int System::add_material(Material m) {
  if (!(m.youngs_modulus > 0) || !(m.poisson_ratio > -1 && m.poisson_ratio < 0.5))
    throw Error(fmt::format("DEM material '{}': needs E > 0 and -1 < nu < 0.5", m.name));
  const std::size_t n = materials_.size();
  std::vector<Interaction> next((n + 1) * (n + 1));
  for (std::size_t a = 0; a < n; ++a)
    for (std::size_t b = 0; b < n; ++b) next[a * (n + 1) + b] = interactions_[a * n + b];
  interactions_ = std::move(next);
  materials_.push_back(std::move(m));
  dirty_ = true;
  return static_cast<int>(n);
}

void System::set_interaction(int a, int b, Interaction i) {
  const int n = static_cast<int>(materials_.size());
  if (a < 0 || b < 0 || a >= n || b >= n)
    throw Error("DEM: set_interaction with an unknown material");
  if (!(i.restitution > 0 && i.restitution <= 1)) throw Error("DEM: restitution must be in (0, 1]");
  if (i.friction < 0 || i.rolling_friction < 0)
    throw Error("DEM: friction coefficients must be >= 0");
  interactions_[a * n + b] = interactions_[b * n + a] = i;
  dirty_ = true;
}

int System::add_template(Template t) {
  if (t.spheres.empty() || !(t.mass > 0) || !(t.volume > 0))
    throw Error(fmt::format("DEM template '{}': needs spheres, mass > 0 and volume > 0", t.name));
  for (auto& s : t.spheres)
    if (s.material < 0 || s.material >= static_cast<int>(materials_.size()))
      throw Error(fmt::format("DEM template '{}': unknown material {}", t.name, s.material));
  const auto& I = t.inertia;
  Quat qp;  // template -> principal
  Vec3 moments{I[0], I[1], I[2]};
  if (I[3] != 0 || I[4] != 0 || I[5] != 0) {
    Eigen::Matrix3d m;
    m << I[0], I[3], I[4], I[3], I[1], I[5], I[4], I[5], I[2];
    Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> es(m);
    Eigen::Matrix3d v = es.eigenvectors();  // columns: principal axes in the template frame
    if (v.determinant() < 0) v.col(2) *= -1;
    qp = quat_from_matrix(v.transpose());
    moments = {es.eigenvalues()(0), es.eigenvalues()(1), es.eigenvalues()(2)};
  }
  if (!(moments.x > 0 && moments.y > 0 && moments.z > 0))
    throw Error(
        fmt::format("DEM template '{}': the inertia tensor must be positive definite", t.name));
  templates_.push_back(std::move(t));
  tmpl_principal_.push_back(qp);
  tmpl_inertia_.push_back(moments);
  return static_cast<int>(templates_.size() - 1);
}

int System::add_clump(int ti, Vec3 x, Quat q, Vec3 v, Vec3 w, int tag) {
  if (ti < 0 || ti >= static_cast<int>(templates_.size()))
    throw Error("DEM: add_clump with an unknown template");
  const Template& t = templates_[ti];
  const Quat qp = tmpl_principal_[ti];
  const int c = static_cast<int>(pos_.size());
  tmpl_.push_back(ti);
  tag_.push_back(tag);
  if (sph_begin_.empty()) sph_begin_.push_back(0);
  mass_.push_back(t.mass);
  inv_mass_.push_back(1.0 / t.mass);
  sqrt_mass_.push_back(std::sqrt(t.mass));
  const Vec3 I = tmpl_inertia_[ti];
  inv_inertia_.push_back({1 / I.x, 1 / I.y, 1 / I.z});
  pos_.push_back(x);
  vel_.push_back(v);
  omega_.push_back(w);
  q = normalized(q);
  const Quat qi = normalized(q * conj(qp));  // principal -> world
  quat_.push_back(qi);
  quat_out_.push_back(q);
  const Vec3 wb = rotate_inv(qi, w);
  ang_mom_.push_back(rotate(qi, Vec3{I.x * wb.x, I.y * wb.y, I.z * wb.z}));
  f_ext_.push_back({});
  t_ext_.push_back({});
  f_contact_.push_back({});
  t_contact_.push_back({});
  clump_wall_power_.push_back(0);
  clump_power_.push_back(0);
  asleep_.push_back(0);
  wake_.push_back(0);
  quiet_.push_back(0);
  motion_.push_back(0);
  f_sleep_.push_back({});
  t_sleep_.push_back({});
  rim_.push_back(bounding_radius(t));
  for (auto& s : t.spheres) {
    sph_clump_.push_back(c);
    sph_mat_.push_back(s.material);
    sph_r_.push_back(s.radius);
    const Vec3 b = rotate(qp, s.offset);
    sph_body_.push_back(b);
    sph_x_.push_back(x + rotate(qi, b));
    sph_arm_.push_back(rotate(qi, b));
  }
  sph_begin_.push_back(static_cast<int>(sph_clump_.size()));
  dirty_ = true;
  return c;
}

int System::add_wall(Wall w) {
  if (w.material < 0 || w.material >= static_cast<int>(materials_.size()))
    throw Error(fmt::format("DEM wall '{}': unknown material {}", w.name, w.material));
  if (w.shape == WallShape::Cylinder && !(w.radius > 0 && w.length > 0))
    throw Error(fmt::format("DEM wall '{}': a cylinder needs radius > 0 and length > 0", w.name));
  walls_.push_back(std::move(w));
  dirty_ = true;
  return static_cast<int>(walls_.size() - 1);
}

Wall& System::wall(int i) {
  dirty_ = true;  // the geometry may change: rebuild the wall lists and wake the sleepers
  wake_all();
  return walls_.at(i);
}

void System::set_velocity(int c, Vec3 v, Vec3 w) {
  wake(c);
  const Vec3 I{1 / inv_inertia_[c].x, 1 / inv_inertia_[c].y, 1 / inv_inertia_[c].z};
  const Vec3 wb = rotate_inv(quat_[c], w);
  const double before = initialized_ ? energies().total() : 0;
  vel_[c] = v;
  omega_[c] = w;
  ang_mom_[c] = rotate(quat_[c], Vec3{I.x * wb.x, I.y * wb.y, I.z * wb.z});
  if (initialized_) energy0_ += energies().total() - before;  // not a loss: keep the budget
}

void System::set_position(int c, Vec3 x, Quat q) {
  wake(c);
  pos_[c] = x;
  q = normalized(q);
  quat_out_[c] = q;
  quat_[c] = normalized(q * conj(tmpl_principal_[tmpl_[c]]));
  dirty_ = true;
}

void System::wake(int c) {
  asleep_.at(c) = 0;
  wake_[c] = 0;
  quiet_[c] = 0;
}

void System::wake_all() {
  for (std::size_t c = 0; c < num_clumps(); ++c) wake(static_cast<int>(c));
}

std::size_t System::num_asleep() const {
  std::size_t n = 0;
  for (char a : asleep_) n += a != 0;
  return n;
}

void System::list_awake() {
  const std::size_t n = num_clumps();
  const auto threads = static_cast<std::size_t>(omp_get_max_threads());
  if (wake_lists_.size() < threads) wake_lists_.resize(threads);
  if (!sleeping() && awake_.size() == n) return;
  awake_.clear();
  for (std::size_t c = 0; c < n; ++c)
    if (!asleep_[c]) awake_.push_back(static_cast<int>(c));
  n_asleep_ = n - awake_.size();
}

std::vector<double> System::volume() const {
  std::vector<double> v(num_clumps());
  for (std::size_t c = 0; c < v.size(); ++c) v[c] = templates_[tmpl_[c]].volume;
  return v;
}

std::vector<double> System::equivalent_diameter() const {
  std::vector<double> v(num_clumps());
  for (std::size_t c = 0; c < v.size(); ++c) v[c] = templates_[tmpl_[c]].equivalent_diameter();
  return v;
}

double System::rayleigh_time() const {
  double tr = 1e300;
  std::vector<char> used(templates_.size(), 0);
  for (int t : tmpl_) used[t] = 1;
  for (std::size_t t = 0; t < templates_.size(); ++t) {
    if (!used[t]) continue;
    const double rho = templates_[t].mass / templates_[t].volume;
    for (auto& s : templates_[t].spheres) {
      const Material& m = materials_[s.material];
      const double g = m.youngs_modulus / (2 * (1 + m.poisson_ratio));
      tr = std::min(tr, M_PI * s.radius * std::sqrt(rho / g) / (0.1631 * m.poisson_ratio + 0.8766));
    }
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

double System::hertz_contact_time(double v) const {
  if (!(v > 0)) return std::numeric_limits<double>::infinity();
  std::vector<char> used_mat(materials_.size(), 0), wall_mat(materials_.size(), 0);
  double r_max = 0, m_min = 1e300;  // t_c shrinks with R* and grows with m*
  for (int t : tmpl_) {
    m_min = std::min(m_min, templates_[t].mass);
    for (auto& s : templates_[t].spheres)
      used_mat[s.material] = 1, r_max = std::max(r_max, s.radius);
  }
  for (auto& w : walls_) wall_mat[w.material] = 1;
  const std::size_t nm = materials_.size();
  double tc = std::numeric_limits<double>::infinity();
  auto hertz = [&](double e_star, double r_star, double m_star) {
    return 2.87 * std::pow(m_star * m_star / (r_star * e_star * e_star * v), 0.2);
  };
  auto e_star = [&](std::size_t a, std::size_t b) {
    const Material &ma = materials_[a], &mb = materials_[b];
    return 1 / ((1 - ma.poisson_ratio * ma.poisson_ratio) / ma.youngs_modulus +
                (1 - mb.poisson_ratio * mb.poisson_ratio) / mb.youngs_modulus);
  };
  for (std::size_t a = 0; a < nm; ++a) {
    if (!used_mat[a]) continue;
    for (std::size_t b = 0; b < nm; ++b) {
      if (used_mat[b]) tc = std::min(tc, hertz(e_star(a, b), 0.5 * r_max, 0.5 * m_min));
      if (wall_mat[b]) tc = std::min(tc, hertz(e_star(a, b), r_max, m_min));
    }
  }
  return tc;
}

void System::initialize() {
  if (pos_.empty()) throw Error("DEM: no clumps");
  if (!initialized_) {
    dt_ = dt();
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
  // Material pair constants.
  const std::size_t nm = materials_.size();
  coefs_.assign(nm * nm, {});
  for (std::size_t a = 0; a < nm; ++a)
    for (std::size_t b = 0; b < nm; ++b) {
      const Material &ma = materials_[a], &mb = materials_[b];
      const Interaction& in = interactions_[a * nm + b];
      Coef& c = coefs_[a * nm + b];
      c.e_star = 1 / ((1 - ma.poisson_ratio * ma.poisson_ratio) / ma.youngs_modulus +
                      (1 - mb.poisson_ratio * mb.poisson_ratio) / mb.youngs_modulus);
      c.g_star = 1 / (2 * (2 - ma.poisson_ratio) * (1 + ma.poisson_ratio) / ma.youngs_modulus +
                      2 * (2 - mb.poisson_ratio) * (1 + mb.poisson_ratio) / mb.youngs_modulus);
      const double le = std::log(in.restitution);
      c.damp = -2 * std::sqrt(5.0 / 6.0) * le / std::sqrt(le * le + M_PI * M_PI);
      c.mu_s = in.friction;
      c.mu_r = in.rolling_friction;
      c.sqrt_2e_star = std::sqrt(2 * c.e_star);
      c.sqrt_8g_star = std::sqrt(8 * c.g_star);
    }
  if (nm > 65535) throw Error("DEM: too many materials");
  if (sleeping()) {
    bool moving_wall = false;
    for (auto& w : walls_) moving_wall |= norm(w.velocity) > 0;
    if (moving_wall || !body_accels_.empty())
      throw Error(
          "DEM: sleeping clumps (sleep_speed > 0) cannot be used with moving walls or extra body "
          "accelerations: nothing would wake the clumps they push");
    if (!(params_.sleep_time >= 0) || !(params_.wake_force > 0))
      throw Error("DEM: sleeping needs sleep_time >= 0 and wake_force > 0");
  }
  // Wall slots.
  slots_.clear();
  max_wall_speed_ = 0;
  for (std::size_t w = 0; w < walls_.size(); ++w) {
    const Wall& wl = walls_[w];
    max_wall_speed_ = std::max(max_wall_speed_, norm(wl.velocity));
    Slot s;
    s.wall = static_cast<int>(w);
    if (wl.shape == WallShape::Plane) {
      s.kind = Slot::Plane, s.point = wl.point, s.normal = normalized(wl.normal);
      slots_.push_back(s);
    } else if (wl.shape == WallShape::Box && wl.inside) {
      for (int k = 0; k < 6; ++k) {
        s.kind = Slot::Plane;
        s.point = (k % 2) ? wl.hi : wl.point;
        s.normal = Vec3{};
        s.normal[k / 2] = (k % 2) ? -1.0 : 1.0;
        slots_.push_back(s);
      }
    } else if (wl.shape == WallShape::Box) {
      s.kind = Slot::BoxOutside, s.point = wl.point, s.hi = wl.hi;
      slots_.push_back(s);
    } else {
      s.kind = Slot::CylinderShell, s.point = wl.point, s.normal = normalized(wl.normal);
      s.radius = wl.radius, s.length = wl.length;
      slots_.push_back(s);
    }
  }
  if (wall_shear_.size() != slots_.size() * num_spheres())  // keep the history over a re-init
    wall_shear_.assign(slots_.size() * num_spheres(), Vec3{});
  wall_active_.assign(walls_.size(), 0);
  for (std::size_t w = 0; w < walls_.size(); ++w) wall_active_[w] = walls_[w].active(time_);
  sph_f_.assign(num_spheres(), {});
  sph_t_.assign(num_spheres(), {});
  sph_x_build_.assign(num_spheres(), Vec3{});
  update_spheres();
  rebuild();
  const double dt_save = dt_;
  dt_ = 0;  // forces at the start without adding a step of tangential displacement
  list_awake();
  compute_forces();
  dt_ = dt_save;
  update_omega();
  if (!initialized_) energy0_ = energies().total();
  initialized_ = true;
  dirty_ = false;
}

Vec3 System::body_accel(int c) const {
  Vec3 a = params_.gravity;
  for (auto& b : body_accels_) {
    if (time_ < b.t_on || time_ >= b.t_off) continue;
    a += b.linear ? b.accel * ((dot(pos_[c], b.axis) - b.origin) / b.length) : b.accel;
  }
  return a;
}

/// Pass 1 of a step over the clumps: half kick with the forces at t_n, drift, rotation, the
/// angular velocity at the half step, the sphere positions. Returns the largest squared sphere
/// displacement since the last neighbour build.
double System::first_half(double h) {
  const int n = static_cast<int>(num_clumps());
  const Vec3 g = params_.gravity;
  const bool extra = !body_accels_.empty();
  double m2 = 0;  // a max is exact in any order
  const int na = static_cast<int>(awake_.size());
#pragma omp parallel for schedule(static) reduction(max : m2) if (na > 512)
  for (int a = 0; a < na; ++a) {
    const int c = awake_[a];
    const Vec3 ab = extra ? body_accel(c) : g;
    Vec3 v = vel_[c] + (0.5 * h * inv_mass_[c]) * (f_contact_[c] + f_ext_[c]) + (0.5 * h) * ab;
    Vec3 L = ang_mom_[c] + (0.5 * h) * (t_contact_[c] + t_ext_[c]);
    vel_[c] = v;
    ang_mom_[c] = L;
    // External work at the half step (gravity is in the potential instead).
    clump_power_[c] = dot(f_ext_[c] + mass_[c] * (ab - g), v) + dot(t_ext_[c], omega_[c]);
    const Vec3 x = pos_[c] + h * v;
    pos_[c] = x;
    Quat q = quat_[c];
    const Vec3 ii = inv_inertia_[c];
    Vec3 w;
    if (ii.x == ii.y && ii.y == ii.z) {
      // Spherical top: omega = L / I in any frame, one exact rotation (world frame).
      double cc, soa;
      w = ii.x * L;
      q = quat_exp(w * h, cc, soa) * q;
    } else {
      // Free rigid body split into exact rotations about the principal axes (symplectic, keeps
      // |L| exactly and the energy to O(dt^2) without drift).
      Vec3 lb = rotate_inv(q, L);
      rotate_about_axis(0, lb.x * ii.x * 0.5 * h, q, lb);
      rotate_about_axis(1, lb.y * ii.y * 0.5 * h, q, lb);
      rotate_about_axis(2, lb.z * ii.z * h, q, lb);
      rotate_about_axis(1, lb.y * ii.y * 0.5 * h, q, lb);
      rotate_about_axis(0, lb.x * ii.x * 0.5 * h, q, lb);
      lb = rotate_inv(q, L);
      w = rotate(q, Vec3{lb.x * ii.x, lb.y * ii.y, lb.z * ii.z});
    }
    // The step's rotations are exact, so |q| leaves 1 only by round-off: one Newton step of
    // 1/sqrt about 1 (error 3/8 e^2 for |q|^2 = 1 + e) replaces a division and a root.
    const double q2 = q.w * q.w + q.x * q.x + q.y * q.y + q.z * q.z;
    const double qn = std::abs(q2 - 1) < 1e-8 ? 1.5 - 0.5 * q2 : 1 / std::sqrt(q2);
    q = {q.w * qn, q.x * qn, q.y * qn, q.z * qn};
    quat_[c] = q;
    omega_[c] = w;
    // Rotation matrix once per clump, then 9 multiply-adds per sphere.
    const double xx = q.x * q.x, yy = q.y * q.y, zz = q.z * q.z, xy = q.x * q.y, xz = q.x * q.z,
                 yz = q.y * q.z, wx = q.w * q.x, wy = q.w * q.y, wz = q.w * q.z;
    const double r00 = 1 - 2 * (yy + zz), r01 = 2 * (xy - wz), r02 = 2 * (xz + wy);
    const double r10 = 2 * (xy + wz), r11 = 1 - 2 * (xx + zz), r12 = 2 * (yz - wx);
    const double r20 = 2 * (xz - wy), r21 = 2 * (yz + wx), r22 = 1 - 2 * (xx + yy);
    for (int s = sph_begin_[c]; s < sph_begin_[c + 1]; ++s) {
      const Vec3 b = sph_body_[s];
      const Vec3 arm{r00 * b.x + r01 * b.y + r02 * b.z, r10 * b.x + r11 * b.y + r12 * b.z,
                     r20 * b.x + r21 * b.y + r22 * b.z};
      sph_arm_[s] = arm;
      sph_x_[s] = x + arm;
      m2 = std::max(m2, norm2(sph_x_[s] - sph_x_build_[s]));
    }
  }
  double power = 0;  // summed in a fixed order (deterministic)
  for (int c = 0; c < n; ++c) power += clump_power_[c];
  work_in_ += h * power;
  return m2;
}

/// Pass 2: the second half kick with the forces at t_n+1, the angular velocity and the
/// reported orientation. Returns the first clump that is not finite or out of bounds, or -1.
int System::second_half(double h) {
  const int n = static_cast<int>(num_clumps());
  const Vec3 g = params_.gravity, lo = params_.bounds_lo, hi = params_.bounds_hi;
  const bool extra = !body_accels_.empty();
  const bool sleep = sleeping() && time_ >= params_.sleep_after;
  const double v_sleep = params_.sleep_speed;
  int bad = n;  // a min is exact in any order
  const int na = static_cast<int>(awake_.size());
  long long fell = 0;  // asleep in this step
#pragma omp parallel for schedule(static) reduction(min : bad) reduction(+ : fell) if (na > 512)
  for (int a = 0; a < na; ++a) {
    const int c = awake_[a];
    const Vec3 ab = extra ? body_accel(c) : g;
    const Vec3 v =
        vel_[c] + (0.5 * h * inv_mass_[c]) * (f_contact_[c] + f_ext_[c]) + (0.5 * h) * ab;
    const Vec3 L = ang_mom_[c] + (0.5 * h) * (t_contact_[c] + t_ext_[c]);
    vel_[c] = v;
    ang_mom_[c] = L;
    const Quat q = quat_[c];
    const Vec3 ii = inv_inertia_[c];
    if (ii.x == ii.y && ii.y == ii.z) {
      omega_[c] = ii.x * L;
    } else {
      const Vec3 lb = rotate_inv(q, L);
      omega_[c] = rotate(q, Vec3{lb.x * ii.x, lb.y * ii.y, lb.z * ii.z});
    }
    quat_out_[c] = q * tmpl_principal_[tmpl_[c]];
    const Vec3 x = pos_[c];
    if (!std::isfinite(x.x + x.y + x.z + v.x + v.y + v.z) || x.x < lo.x || x.y < lo.y ||
        x.z < lo.z || x.x > hi.x || x.y > hi.y || x.z > hi.z)
      bad = std::min(bad, c);
    if (!sleep) continue;
    motion_[c] = norm(v) + norm(omega_[c]) * rim_[c];
    quiet_[c] = motion_[c] < v_sleep ? quiet_[c] + h : 0;
    if (quiet_[c] >= params_.sleep_time && quiet_[c] > 0) {
      asleep_[c] = 1;
      ++fell;
      vel_[c] = omega_[c] = ang_mom_[c] = Vec3{};
      motion_[c] = 0;
      f_sleep_[c] = f_ext_[c];
      t_sleep_[c] = t_ext_[c];
      clump_power_[c] = clump_wall_power_[c] = 0;
    }
  }
  sleep_stats_.sleeps += fell;
  // Sleepers woken by this step's forces move again from the next step.
  if (n_asleep_ > 0)
    for (int c = 0; c < n; ++c)
      if (asleep_[c] && wake_[c]) {
        ++(wake_[c] == 2 ? sleep_stats_.wakes_by_load : sleep_stats_.wakes_by_contact);
        wake(c);
      }
  return bad < n ? bad : -1;
}

void System::update_omega() {
  const int n = static_cast<int>(num_clumps());
#pragma omp parallel for schedule(static) if (n > 512)
  for (int c = 0; c < n; ++c) {
    const Quat q = quat_[c];
    const Vec3 lb = rotate_inv(q, ang_mom_[c]);
    const Vec3 ii = inv_inertia_[c];
    omega_[c] = rotate(q, Vec3{lb.x * ii.x, lb.y * ii.y, lb.z * ii.z});
    quat_out_[c] = q * tmpl_principal_[tmpl_[c]];
  }
}

void System::update_spheres() {
  const int n = static_cast<int>(num_clumps());
#pragma omp parallel for schedule(static) if (n > 512)
  for (int c = 0; c < n; ++c) {
    const Quat q = quat_[c];
    const Vec3 x = pos_[c];
    for (int s = sph_begin_[c]; s < sph_begin_[c + 1]; ++s) {
      const Vec3 arm = rotate(q, sph_body_[s]);
      sph_arm_[s] = arm;
      sph_x_[s] = x + arm;
    }
  }
}

void System::fail(int bad) const {
  {
    const Vec3 x = pos_[bad], v = vel_[bad];
    throw Error(fmt::format(
        "DEM: clump {} (tag {}) at t = {:.6g} s (step {}) has position ({:.4g}, {:.4g}, {:.4g}) m, "
        "velocity "
        "({:.4g}, {:.4g}, {:.4g}) m/s: {} (time step too large, overlapping start, or a wall "
        "missing?)",
        bad, tag_[bad], time_, steps_, x.x, x.y, x.z, v.x, v.y, v.z,
        std::isfinite(x.x + x.y + x.z + v.x + v.y + v.z) ? "left the DEM bounds" : "not finite"));
  }
}

void System::step() {
  prepare();
  // A wall that switches during this step wakes the sleepers before it starts, so that they
  // take the whole step.
  bool switched = false;
  for (std::size_t w = 0; w < walls_.size(); ++w)
    switched |= walls_[w].active(time_ + dt_) != static_cast<bool>(wall_active_[w]);
  if (switched) wake_all();
  list_awake();  // the clumps this step integrates
  const double m2 = first_half(dt_);
  time_ += dt_;
  for (std::size_t w = 0; w < walls_.size(); ++w) wall_active_[w] = walls_[w].active(time_);
  const double half = 0.5 * params_.skin;
  if (switched || m2 > half * half || max_wall_speed_ * (time_ - wall_build_time_) > half)
    rebuild();
  compute_forces();
  const int bad = second_half(dt_);
  ++steps_;
  if (bad >= 0) fail(bad);
}

void System::advance(long long n) {
  for (long long i = 0; i < n; ++i) step();
}

}  // namespace uwb::dem
