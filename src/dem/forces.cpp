// The force loop: pair forces computed once by the i side (which sums its own share), then per
// clump sums in which each sphere gathers its j-side pairs and wall contacts in a fixed order. No
// atomics, so the result is bit-identical for any thread count.
#include <fmt/format.h>
#include <omp.h>

#include "contact_law.hpp"
#include "uwblast/core/error.hpp"
#include "walls.hpp"

namespace uwb::dem {

/// Pass over the spheres of the awake clumps: each pair's force is computed once, by its i side
/// when i is awake (which sums its own share at once), else by its j side (a sleeper's own sums
/// are not needed). The j side is stored for the gather below. Pairs of two sleepers are skipped:
/// neither moved, so their force and history are unchanged and unused.
template <class L>
void System::pair_forces(const L&) {
  const double dt = dt_;
  const Vec3* x = sph_x_.data();
  const Vec3* arm = sph_arm_.data();
  const double* rad = sph_r_.data();
  const int* clump = sph_clump_.data();
  const Vec3* vel = vel_.data();
  const Vec3* om = omega_.data();
  const char* asleep = asleep_.data();
  const double v_wake = params_.sleep_speed;
  const bool any_asleep = n_asleep_ > 0;
  // Pair p between spheres i and j: stores the force and torque on j, returns those on i.
  auto pair = [&](int p, int i, int j, Vec3& fi, Vec3& ti) {
    const Vec3 d = x[j] - x[i];
    const double d2 = norm2(d), rs = pair_rsum_[p];
    if (d2 >= rs * rs) {
      pair_shear_[p] = pair_f_[p] = pair_tj_[p] = Vec3{};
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
    L::contact(coefs_[pair_coef_[p]], delta, pair_rstar_[p], pair_sqrt_mstar_[p], n, vj - vi,
               om[ci], om[cj], arm[i] + li, arm[j] - lj, dt, pair_shear_[p], f, tri, trj);
    pair_f_[p] = f;                           // on j; -f on i
    pair_tj_[p] = cross(-1.0 * lj, f) + trj;  // on j, about its centre
    fi -= f;
    ti += cross(li, -1.0 * f) + tri;
    return norm2(f) > 0;
  };
  const int na = static_cast<int>(awake_.size());
  for (auto& w : wake_lists_) w.clear();
#pragma omp parallel if (na > 64)
  {
    std::vector<int>& wakes = wake_lists_[omp_get_thread_num()];
#pragma omp for schedule(static)
    for (int k = 0; k < na; ++k) {
      const int c = awake_[k];
      const bool moving = motion_[c] > v_wake;  // it wakes the sleepers it touches
      for (int i = sph_begin_[c]; i < sph_begin_[c + 1]; ++i) {
        Vec3 fi, ti;
        for (int p = sph_ipair_start_[i]; p < sph_ipair_start_[i + 1]; ++p) {
          const int j = pair_j_[p];
          if (pair(p, i, j, fi, ti) && any_asleep && moving && asleep[clump[j]])
            wakes.push_back(clump[j]);
        }
        sph_f_[i] = fi;
        sph_t_[i] = ti;
        if (!any_asleep) continue;
        for (int e = sph_jpair_start_[i]; e < sph_jpair_start_[i + 1]; ++e) {
          const int p = sph_jpair_entry_[e], other = pair_i_[p];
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
/// mass. Then the sleepers to wake: those a moving clump touched (flags, so the order of the
/// per-thread lists does not matter) and those whose external load changed.
template <class L>
void System::clump_sums(const L&) {
  const int n = static_cast<int>(num_clumps());
  const int ns = static_cast<int>(num_spheres());
  const int nm = static_cast<int>(materials_.size());
  const double dt = dt_, t = time_;
  const int na = static_cast<int>(awake_.size());
#pragma omp parallel for schedule(static) if (na > 64)
  for (int a = 0; a < na; ++a) {
    const int c = awake_[a];
    Vec3 fc, tc;
    double power = 0;
    for (int s = sph_begin_[c]; s < sph_begin_[c + 1]; ++s) {
      Vec3 f = sph_f_[s], tq = sph_t_[s];
      for (int k = sph_jpair_start_[s]; k < sph_jpair_start_[s + 1]; ++k) {
        const int p = sph_jpair_entry_[k];
        f += pair_f_[p];
        tq += pair_tj_[p];
      }
      for (int k = sph_slot_start_[s]; k < sph_slot_start_[s + 1]; ++k) {
        const int slot = sph_slot_entry_[k];
        const Slot& sl = slots_[slot];
        const Wall& w = walls_[sl.wall];
        Vec3& shear = wall_shear_[static_cast<std::size_t>(slot) * ns + s];
        if (!w.active(t)) {
          shear = Vec3{};
          continue;
        }
        Vec3 nw;
        const double r = sph_r_[s];
        const double gap = detail::slot_gap(sl, w.shift(t), sph_x_[s], r, nw);
        if (gap >= 0) {
          shear = Vec3{};
          continue;
        }
        const double delta = -gap;
        const Vec3 l = (r - 0.5 * delta) * nw;  // contact -> sphere centre
        const Vec3 wv = w.velocity_at(t);
        const Vec3 v = vel_[c] + cross(omega_[c], sph_arm_[s] - l) - wv;
        Vec3 fw, twall, tr;  // the wall is side a (at rest in rotation), the sphere side b
        L::contact(coefs_[sph_mat_[s] * nm + w.material], delta, r, sqrt_mass_[c], nw, v, Vec3{},
                   omega_[c], Vec3{}, sph_arm_[s] - l, dt, shear, fw, twall, tr);
        f += fw;
        tq += cross(-1.0 * l, fw) + tr;
        power += dot(fw, wv);
      }
      fc += f;
      tc += cross(sph_arm_[s], f) + tq;
    }
    f_contact_[c] = fc;
    t_contact_[c] = tc;
    clump_wall_power_[c] = power;
  }
  if (n_asleep_ > 0) {
    for (auto& w : wake_lists_)
      for (int c : w) wake_[c] = 1;
    for (int c = 0; c < n; ++c)
      if (asleep_[c] && !wake_[c] && load_changed(c)) wake_[c] = 2;
  }
  if (max_wall_speed_ > 0) {
    double p = 0;
    for (int c = 0; c < n; ++c) p += clump_wall_power_[c];
    work_in_ += dt_ * p;
  }
}

/// A sleeper's external load (the fluid force) has changed since it fell asleep.
bool System::load_changed(int c) const {
  const double w = params_.wake_force * mass_[c] * norm(params_.gravity);
  return norm(f_ext_[c] - f_sleep_[c]) > w || norm(t_ext_[c] - t_sleep_[c]) > w * rim_[c];
}

void System::compute_forces() {
  const auto& m = params_.model;
  if (m.normal != "hertz" || m.tangential != "mindlin")
    throw Error(fmt::format(
        "DEM contact model normal='{}' tangential='{}' unknown; available: hertz, mindlin",
        m.normal, m.tangential));
  using law::CdtRolling, law::EdemRolling, law::HertzNormal, law::MindlinTangential, law::NoRolling;
  if (m.rolling == "cdt") {
    const law::Law<HertzNormal, MindlinTangential, CdtRolling> l;
    pair_forces(l);
    clump_sums(l);
  } else if (m.rolling == "edem") {
    const law::Law<HertzNormal, MindlinTangential, EdemRolling> l;
    pair_forces(l);
    clump_sums(l);
  } else if (m.rolling == "none") {
    const law::Law<HertzNormal, MindlinTangential, NoRolling> l;
    pair_forces(l);
    clump_sums(l);
  } else {
    throw Error(
        fmt::format("DEM rolling model '{}' unknown; available: cdt, edem, none", m.rolling));
  }
}

std::size_t System::num_contacts() const {
  std::size_t k = 0;
  if (sph_slot_start_.size() != num_spheres() + 1) return k;  // not prepared yet
  for (std::size_t p = 0; p < pair_i_.size(); ++p)
    if (norm2(sph_x_[pair_j_[p]] - sph_x_[pair_i_[p]]) < pair_rsum_[p] * pair_rsum_[p]) ++k;
  const int ns = static_cast<int>(num_spheres());
  for (int s = 0; s < ns; ++s)
    for (int k2 = sph_slot_start_[s]; k2 < sph_slot_start_[s + 1]; ++k2) {
      const Slot& sl = slots_[sph_slot_entry_[k2]];
      const Wall& w = walls_[sl.wall];
      Vec3 n;
      if (w.active(time_) && detail::slot_gap(sl, w.shift(time_), sph_x_[s], sph_r_[s], n) < 0) ++k;
    }
  return k;
}

Energies System::energies() const {
  Energies e;
  if (sph_slot_start_.size() != num_spheres() + 1) return e;  // not prepared yet
  const int n = static_cast<int>(num_clumps());
  for (int c = 0; c < n; ++c) {
    e.kinetic_translational += 0.5 * mass_[c] * norm2(vel_[c]);
    e.kinetic_rotational += 0.5 * dot(ang_mom_[c], omega_[c]);
    e.potential -= mass_[c] * dot(params_.gravity, pos_[c]);
  }
  using L = law::Law<law::HertzNormal, law::MindlinTangential, law::NoRolling>;
  for (std::size_t p = 0; p < pair_i_.size(); ++p) {
    const double dist = norm(sph_x_[pair_j_[p]] - sph_x_[pair_i_[p]]);
    if (dist < pair_rsum_[p])
      e.elastic +=
          L::energy(coefs_[pair_coef_[p]], pair_rsum_[p] - dist, pair_rstar_[p], pair_shear_[p]);
  }
  const int ns = static_cast<int>(num_spheres());
  const int nm = static_cast<int>(materials_.size());
  for (int s = 0; s < ns; ++s)
    for (int k = sph_slot_start_[s]; k < sph_slot_start_[s + 1]; ++k) {
      const int slot = sph_slot_entry_[k];
      const Slot& sl = slots_[slot];
      const Wall& w = walls_[sl.wall];
      Vec3 nn;
      const double gap = detail::slot_gap(sl, w.shift(time_), sph_x_[s], sph_r_[s], nn);
      if (w.active(time_) && gap < 0)
        e.elastic += L::energy(coefs_[sph_mat_[s] * nm + w.material], -gap, sph_r_[s],
                               wall_shear_[static_cast<std::size_t>(slot) * ns + s]);
    }
  e.work_in = work_in_;
  e.dissipated = work_in_ - (e.total() - energy0_);
  return e;
}

}  // namespace uwb::dem
