// The force loop: pair forces computed once by the i side (which sums its own share), then per
// clump sums in which each sphere gathers its j-side pairs and wall contacts in a fixed order. No
// atomics, so the result is bit-identical for any thread count.
#include <omp.h>

#include "contact_law.hpp"
#include "uwblast/dem/system.hpp"
#include "walls.hpp"

namespace uwb::dem {

/// Pass over the spheres of the awake clumps: each pair's force is computed once, by its i side
/// when i is awake (which sums its own share at once), else by its j side (a sleeper's own sums
/// are not needed). The j side is stored for the gather below. Pairs of two sleepers are skipped:
/// neither moved, so their force and history are unchanged and unused.
template <class L>
void System::pair_forces() {
  const double dt = dt_;
  const Vec3* x = sp_.x.data();
  const Vec3* arm = sp_.arm.data();
  const double* rad = sp_.radius.data();
  const int* clump = sp_.clump.data();
  const Vec3* vel = cl_.vel.data();
  const Vec3* om = cl_.omega.data();
  const char* asleep = sleep_.asleep.data();
  const PairCoef* coef = materials_.coefs.data();
  PairList& pl = contacts_.pairs;
  const double v_wake = params_.sleep_speed;
  const bool any_asleep = sleep_.n_asleep > 0;
  // Pair p between spheres i and j: stores the force and torque on j, returns those on i.
  auto pair = [&](int p, int i, int j, Vec3& fi, Vec3& ti) {
    const Vec3 d = x[j] - x[i];
    const double d2 = norm2(d), rs = pl.rsum[p];
    if (d2 >= rs * rs) {
      pl.shear[p] = pl.f[p] = pl.tj[p] = Vec3{};
      return false;
    }
    const double dist = std::sqrt(d2);
    const Vec3 n = d * (1.0 / dist);  // one division, not three
    const double delta = rs - dist;
    const int ci = clump[i], cj = clump[j];
    const Vec3 li = (rad[i] - 0.5 * delta) * n,
               lj = (rad[j] - 0.5 * delta) * n;  // centre -> contact
    const Vec3 vi = vel[ci] + cross(om[ci], arm[i] + li);
    const Vec3 vj = vel[cj] + cross(om[cj], arm[j] - lj);
    Vec3 f, tri, trj;
    L::contact(coef[pl.coef[p]], delta, pl.rstar[p], pl.sqrt_mstar[p], n, vj - vi, om[ci], om[cj],
               arm[i] + li, arm[j] - lj, dt, pl.shear[p], f, tri, trj);
    pl.f[p] = f;                           // on j; -f on i
    pl.tj[p] = cross(-1.0 * lj, f) + trj;  // on j, about its centre
    fi -= f;
    ti += cross(li, -1.0 * f) + tri;
    return norm2(f) > 0;
  };
  const int na = static_cast<int>(sleep_.awake.size());
  for (auto& w : sleep_.wake_lists) w.clear();
#pragma omp parallel if (na > 64)
  {
    std::vector<int>& wakes = sleep_.wake_lists[omp_get_thread_num()];
#pragma omp for schedule(static)
    for (int k = 0; k < na; ++k) {
      const int c = sleep_.awake[k];
      const bool moving = sleep_.motion[c] > v_wake;  // it wakes the sleepers it touches
      for (int i = cl_.sph_begin[c]; i < cl_.sph_begin[c + 1]; ++i) {
        Vec3 fi, ti;
        for (int p = pl.i_start[i]; p < pl.i_start[i + 1]; ++p) {
          const int j = pl.j[p];
          if (pair(p, i, j, fi, ti) && any_asleep && moving && asleep[clump[j]])
            wakes.push_back(clump[j]);
        }
        sp_.f[i] = fi;
        sp_.t[i] = ti;
        if (!any_asleep) continue;
        for (int e = pl.j_start[i]; e < pl.j_start[i + 1]; ++e) {
          const int p = pl.j_entry[e], other = pl.i[p];
          if (!asleep[clump[other]]) continue;  // computed by its awake i side
          Vec3 fo, to;                          // the sleeper's share: not needed
          if (pair(p, other, i, fo, to) && moving) wakes.push_back(clump[other]);
        }
      }
    }
  }
}

/// Pass over the awake clumps: each sphere gathers the j side of its pairs and its wall contacts
/// (in a fixed order), then the clump sums its spheres' forces and torques about the centre of
/// mass.
template <class L>
void System::clump_sums() {
  const int n = static_cast<int>(num_clumps());
  const int ns = static_cast<int>(num_spheres());
  const int nm = static_cast<int>(materials_.size());
  const double dt = dt_, t = time_;
  const PairList& pl = contacts_.pairs;
  WallContacts& wc = contacts_.walls;
  const int na = static_cast<int>(sleep_.awake.size());
#pragma omp parallel for schedule(static) if (na > 64)
  for (int a = 0; a < na; ++a) {
    const int c = sleep_.awake[a];
    Vec3 fc, tc;
    double power = 0;
    for (int s = cl_.sph_begin[c]; s < cl_.sph_begin[c + 1]; ++s) {
      Vec3 f = sp_.f[s], tq = sp_.t[s];
      for (int k = pl.j_start[s]; k < pl.j_start[s + 1]; ++k) {
        const int p = pl.j_entry[k];
        f += pl.f[p];
        tq += pl.tj[p];
      }
      for (int k = wc.slot_start[s]; k < wc.slot_start[s + 1]; ++k) {
        const int slot = wc.slot_entry[k];
        const WallSlot& sl = walls_.slots[slot];
        const Wall& w = walls_.walls[sl.wall];
        Vec3& shear = wc.shear[static_cast<std::size_t>(slot) * ns + s];
        if (!w.active(t)) {
          shear = Vec3{};
          continue;
        }
        Vec3 nw;
        const double r = sp_.radius[s];
        const double gap = detail::slot_gap(sl, w.shift(t), sp_.x[s], r, nw);
        if (gap >= 0) {
          shear = Vec3{};
          continue;
        }
        const double delta = -gap;
        const Vec3 l = (r - 0.5 * delta) * nw;  // contact -> sphere centre
        const Vec3 wv = w.velocity_at(t);
        const Vec3 v = cl_.vel[c] + cross(cl_.omega[c], sp_.arm[s] - l) - wv;
        Vec3 fw, twall, tr;  // the wall is side a (at rest in rotation), the sphere side b
        L::contact(materials_.coefs[sp_.material[s] * nm + w.material], delta, r, cl_.sqrt_mass[c],
                   nw, v, Vec3{}, cl_.omega[c], Vec3{}, sp_.arm[s] - l, dt, shear, fw, twall, tr);
        f += fw;
        tq += cross(-1.0 * l, fw) + tr;
        power += dot(fw, wv);
      }
      fc += f;
      tc += cross(sp_.arm[s], f) + tq;
    }
    cl_.f_contact[c] = fc;
    cl_.t_contact[c] = tc;
    cl_.wall_power[c] = power;
  }
  if (walls_.max_speed > 0) {
    for (int c = 0; c < n; ++c) work_in_.add(dt_ * cl_.wall_power[c]);
  }
}

/// The sleepers to wake: those a moving clump touched (flags, so the order of the per-thread
/// lists does not matter) and those whose external load changed.
void System::wake_requests() {
  if (sleep_.n_asleep == 0) return;
  for (auto& w : sleep_.wake_lists)
    for (int c : w) sleep_.wake[c] = 1;
  for (int c = 0; c < static_cast<int>(num_clumps()); ++c)
    if (sleep_.asleep[c] && !sleep_.wake[c] && load_changed(c)) sleep_.wake[c] = 2;
}

/// A sleeper's external load (the fluid force) has changed since it fell asleep.
bool System::load_changed(int c) const {
  const double w = params_.wake_force * cl_.mass[c] * norm(params_.gravity);
  return norm(cl_.f_ext[c] - sleep_.f_sleep[c]) > w ||
         norm(cl_.t_ext[c] - sleep_.t_sleep[c]) > w * sleep_.rim[c];
}

/// One dispatch per force pass: the loops are compiled for the chosen laws.
void System::compute_forces() {
  std::visit(
      [&](const auto& normal, const auto& tangential, const auto& rolling) {
        using L = law::Law<std::decay_t<decltype(normal)>, std::decay_t<decltype(tangential)>,
                           std::decay_t<decltype(rolling)>>;
        pair_forces<L>();
        clump_sums<L>();
      },
      laws_->normal, laws_->tangential, laws_->rolling);
  compute_block_forces();
  if (bonds_.size() > 0) bond_forces();
  wake_requests();
}

}  // namespace uwb::dem
