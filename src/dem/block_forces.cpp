// The force pass of the flat-faced blocks: each block pair's manifold (shape::collide) and its
// force once per pair (block_law.hpp), stored per pair; then per awake block, in a fixed order,
// the sum of its pairs and its wall contacts. No atomics, so the result is bit-identical for any
// thread count. Runs after the sphere passes (System::compute_forces).
#include <omp.h>

#include "block_law.hpp"
#include "contact_law.hpp"
#include "uwblast/dem/system.hpp"

namespace uwb::dem {

namespace {

block_law::Body body_of(const ClumpState& cl, int c) {
  return {cl.pos[c], cl.vel[c], cl.omega[c]};
}

}  // namespace

/// Pass over the block pairs. Pairs of two sleepers are skipped (neither moved: their force and
/// springs are unchanged); a touching pair of a sleeper and a clump faster than sleep_speed
/// wakes the sleeper.
template <class L>
void System::block_pair_forces() {
  BlockContacts& bc = blocks_;
  BlockPairs& pl = bc.pairs;
  const int np = static_cast<int>(pl.size());
  const char* asleep = sleep_.asleep.data();
  const double v_wake = params_.sleep_speed;
  const bool any_asleep = sleep_.n_asleep > 0;
  const PairCoef* coef = materials_.coefs.data();
#pragma omp parallel if (np > 64)
  {
    std::vector<int>& wakes = sleep_.wake_lists[omp_get_thread_num()];
    shape::Manifold m;  // per thread, not per pair: its 16 points are 1 kB to initialise
    block_law::NextSprings next;
#pragma omp for schedule(static)
    for (int p = 0; p < np; ++p) {
      const int a = pl.a[p], b = pl.b[p], ca = bc.clump[a], cb = bc.clump[b];
      if (any_asleep && asleep[ca] && asleep[cb]) continue;
      m.count = 0;
      shape::collide(bc.box[a], bc.box[b], m);
      pl.f[p] = block_law::manifold_force<L>(coef[pl.coef[p]], m, 1.0, pl.rstar[p], pl.mstar[p],
                                             body_of(cl_, ca), body_of(cl_, cb), dt_, pl.springs, p,
                                             next, pl.ta[p], pl.tb[p]);
      block_law::store(pl.springs, p, next);
      if (any_asleep && m.count > 0) {
        if (asleep[ca] && sleep_.motion[cb] > v_wake) wakes.push_back(ca);
        if (asleep[cb] && sleep_.motion[ca] > v_wake) wakes.push_back(cb);
      }
    }
  }
}

/// Pass over the awake blocks: the pairs where the block is a, then those where it is b, then
/// its wall slots, each in list order.
template <class L>
void System::block_sums() {
  BlockContacts& bc = blocks_;
  const BlockPairs& pl = bc.pairs;
  BlockWallContacts& wc = bc.walls;
  const int nm = static_cast<int>(materials_.size());
  const double dt = dt_, t = time_;
  const int na = static_cast<int>(sleep_.awake.size());
  shape::Manifold m;
  block_law::NextSprings next;
#pragma omp parallel for schedule(static) if (na > 64) firstprivate(m, next)
  for (int i = 0; i < na; ++i) {
    const int c = sleep_.awake[i], k = bc.block_of[c];
    if (k < 0) continue;
    Vec3 fc, tc;
    double power = 0;
    for (int p = pl.a_start[k]; p < pl.a_start[k + 1]; ++p) fc -= pl.f[p], tc += pl.ta[p];
    for (int e = pl.b_start[k]; e < pl.b_start[k + 1]; ++e) {
      const int p = pl.b_entry[e];
      fc += pl.f[p], tc += pl.tb[p];
    }
    for (int e = wc.slot_start[k]; e < wc.slot_start[k + 1]; ++e) {
      const WallSlot& sl = walls_.slots[wc.slot_entry[e]];
      const Wall& w = walls_.walls[sl.wall];
      m.count = 0;
      if (w.active(t)) block_law::collide_slot(sl, w.shift(t), bc.box[k], m);
      const Vec3 wv = w.velocity_at(t);
      Vec3 t_wall, t_block;
      // The wall is side a (sharp: R* = r, m* = the block's mass), the block side b.
      const Vec3 f = block_law::manifold_force<L>(
          materials_.coefs[bc.material[k] * nm + w.material], m, -1.0, bc.rounding[k], cl_.mass[c],
          {bc.box[k].centre, wv, {}}, body_of(cl_, c), dt, wc.springs, e, next, t_wall, t_block);
      block_law::store(wc.springs, e, next);
      fc += f;
      tc += t_block;
      power += dot(f, wv);
    }
    cl_.f_contact[c] = fc;
    cl_.t_contact[c] = tc;
    bc.wall_power[k] = power;
  }
  if (walls_.max_speed > 0) {
    for (std::size_t k = 0; k < bc.size(); ++k)
      if (owns(bc.clump[k])) work_in_.add(dt_ * bc.wall_power[k]);
  }
}

/// The blocks' force pass for the chosen normal and tangential laws, without rolling friction.
template <class N, class T>
void System::block_forces() {
  using L = law::Law<N, T, law::NoRolling>;
  block_pair_forces<L>();
  block_sums<L>();
}

void System::compute_block_forces() {
  if (blocks_.size() == 0) return;
  std::visit(
      [&](const auto& normal, const auto& tangential) {
        block_forces<std::decay_t<decltype(normal)>, std::decay_t<decltype(tangential)>>();
      },
      laws_->normal, laws_->tangential);
}

}  // namespace uwb::dem
