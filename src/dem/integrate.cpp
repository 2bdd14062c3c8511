// The time step's two passes over the clumps: velocity Verlet for translation, a symplectic
// splitting of the free rigid body for rotation, and the sleeping of slow clumps.
#include <cmath>

#include "uwblast/dem/system.hpp"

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

}  // namespace

Vec3 System::body_accel(int c) const {
  Vec3 a = params_.gravity;
  for (auto& b : body_accels_) {
    if (time_ < b.t_on || time_ >= b.t_off) continue;
    a += b.linear ? b.accel * ((dot(cl_.pos[c], b.axis) - b.origin) / b.length) : b.accel;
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
  const int na = static_cast<int>(sleep_.awake.size());
#pragma omp parallel for schedule(static) reduction(max : m2) if (na > 512)
  for (int a = 0; a < na; ++a) {
    const int c = sleep_.awake[a];
    const Vec3 ab = extra ? body_accel(c) : g;
    Vec3 v = cl_.vel[c] + (0.5 * h * cl_.inv_mass[c]) * (cl_.f_contact[c] + cl_.f_ext[c]) +
             (0.5 * h) * ab;
    Vec3 L = cl_.ang_mom[c] + (0.5 * h) * (cl_.t_contact[c] + cl_.t_ext[c]);
    cl_.vel[c] = v;
    cl_.ang_mom[c] = L;
    // External work at the half step (gravity is in the potential instead).
    cl_.power[c] = dot(cl_.f_ext[c] + cl_.mass[c] * (ab - g), v) + dot(cl_.t_ext[c], cl_.omega[c]);
    const Vec3 x = cl_.pos[c] + h * v;
    cl_.pos[c] = x;
    Quat q = cl_.quat[c];
    const Vec3 ii = cl_.inv_inertia[c];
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
    cl_.quat[c] = q;
    cl_.omega[c] = w;
    // Rotation matrix once per clump, then 9 multiply-adds per sphere.
    const double xx = q.x * q.x, yy = q.y * q.y, zz = q.z * q.z, xy = q.x * q.y, xz = q.x * q.z,
                 yz = q.y * q.z, wx = q.w * q.x, wy = q.w * q.y, wz = q.w * q.z;
    const double r00 = 1 - 2 * (yy + zz), r01 = 2 * (xy - wz), r02 = 2 * (xz + wy);
    const double r10 = 2 * (xy + wz), r11 = 1 - 2 * (xx + zz), r12 = 2 * (yz - wx);
    const double r20 = 2 * (xz - wy), r21 = 2 * (yz + wx), r22 = 1 - 2 * (xx + yy);
    for (int s = cl_.sph_begin[c]; s < cl_.sph_begin[c + 1]; ++s) {
      const Vec3 b = sp_.body[s];
      const Vec3 arm{r00 * b.x + r01 * b.y + r02 * b.z, r10 * b.x + r11 * b.y + r12 * b.z,
                     r20 * b.x + r21 * b.y + r22 * b.z};
      sp_.arm[s] = arm;
      sp_.x[s] = x + arm;
      m2 = std::max(m2, norm2(sp_.x[s] - sp_.x_build[s]));
    }
  }
  for (int c = 0; c < n; ++c)
    if (owns(c) && cl_.power[c] != 0) work_in_.add(h * cl_.power[c]);  // a ghost's: its owner's
  return m2;
}

/// Pass 2: the second half kick with the forces at t_n+1, the angular velocity and the
/// reported orientation. Returns the first clump that is not finite or out of bounds, or -1.
int System::second_half(double h) {
  const int n = static_cast<int>(num_clumps());
  const Vec3 g = params_.gravity, lo = params_.bounds_lo, hi = params_.bounds_hi;
  const bool extra = !body_accels_.empty();
  const bool sleep = sleeping() && time_ >= params_.sleep_after;
  int bad = n;  // a min is exact in any order
  const int na = static_cast<int>(sleep_.awake.size());
  long long fell = 0;  // asleep in this step
#pragma omp parallel for schedule(static) reduction(min : bad) reduction(+ : fell) if (na > 512)
  for (int a = 0; a < na; ++a) {
    const int c = sleep_.awake[a];
    const Vec3 ab = extra ? body_accel(c) : g;
    const Vec3 v = cl_.vel[c] + (0.5 * h * cl_.inv_mass[c]) * (cl_.f_contact[c] + cl_.f_ext[c]) +
                   (0.5 * h) * ab;
    const Vec3 L = cl_.ang_mom[c] + (0.5 * h) * (cl_.t_contact[c] + cl_.t_ext[c]);
    cl_.vel[c] = v;
    cl_.ang_mom[c] = L;
    const Quat q = cl_.quat[c];
    const Vec3 ii = cl_.inv_inertia[c];
    if (ii.x == ii.y && ii.y == ii.z) {
      cl_.omega[c] = ii.x * L;
    } else {
      const Vec3 lb = rotate_inv(q, L);
      cl_.omega[c] = rotate(q, Vec3{lb.x * ii.x, lb.y * ii.y, lb.z * ii.z});
    }
    cl_.quat_out[c] = q * templates_.principal[cl_.tmpl[c]];
    const Vec3 x = cl_.pos[c];
    if (!std::isfinite(x.x + x.y + x.z + v.x + v.y + v.z) || x.x < lo.x || x.y < lo.y ||
        x.z < lo.z || x.x > hi.x || x.y > hi.y || x.z > hi.z)
      bad = std::min(bad, c);
    if (sleep) fell += fall_asleep(c, h);
  }
  sleep_.stats.sleeps += fell;
  // Sleepers woken by this step's forces move again from the next step.
  if (sleep_.n_asleep > 0) {
    for (int c = 0; c < n; ++c) {
      if (!owns(c)) {
        sleep_.wake[c] = 0;  // a ghost wakes on its owner, which sees the same contact
      } else if (sleep_.asleep[c] && sleep_.wake[c]) {
        ++(sleep_.wake[c] == 2 ? sleep_.stats.wakes_by_load : sleep_.stats.wakes_by_contact);
        sleep_.wake_clump(c);
      }
    }
  }
  return bad < n ? bad : -1;
}

/// Sleeping: a clump slower than sleep_speed for sleep_time stops (returns 1 if it fell asleep).
int System::fall_asleep(int c, double h) {
  sleep_.motion[c] = norm(cl_.vel[c]) + norm(cl_.omega[c]) * sleep_.rim[c];
  sleep_.quiet[c] = sleep_.motion[c] < params_.sleep_speed ? sleep_.quiet[c] + h : 0;
  if (!(sleep_.quiet[c] >= params_.sleep_time && sleep_.quiet[c] > 0)) return 0;
  sleep_.asleep[c] = 1;
  cl_.vel[c] = cl_.omega[c] = cl_.ang_mom[c] = Vec3{};
  sleep_.motion[c] = 0;
  sleep_.f_sleep[c] = cl_.f_ext[c];
  sleep_.t_sleep[c] = cl_.t_ext[c];
  cl_.power[c] = cl_.wall_power[c] = 0;
  return 1;
}

}  // namespace uwb::dem
