// Contact detection of the flat-faced blocks: a cell list over the block centres, the half list
// of block pairs whose separating-axis gap bound (shape::gap_bound) is below the skin, the
// candidate wall slots of each block (bounding sphere within the skin), and the springs carried
// over a rebuild by their keys (pair (a, b); block and slot).
#include <algorithm>
#include <cmath>

#include "uwblast/dem/block_contacts.hpp"
#include "uwblast/dem/fill.hpp"
#include "walls.hpp"

namespace uwb::dem {

void SpringTable::copy_from(std::size_t to, const SpringTable& from, std::size_t k) {
  count[to] = from.count[k];
  for (int i = 0; i < kSlots; ++i) {
    feature[to * kSlots + i] = from.feature[k * kSlots + i];
    shear[to * kSlots + i] = from.shear[k * kSlots + i];
  }
}

void BlockContacts::add_clump(int c, const Template& t, const Quat& principal_frame) {
  block_of.push_back(-1);
  if (!t.box) return;
  block_of[c] = static_cast<std::int32_t>(clump.size());
  clump.push_back(c);
  half_edges.push_back(t.box->half_edges);
  rounding.push_back(t.box->rounding);
  material.push_back(t.box->material);
  bound.push_back(bounding_radius(t));
  principal.push_back(principal_frame);
  box.push_back({});
  x_build.push_back({});
  q_build.push_back({});
  wall_power.push_back(0);
}

void BlockContacts::update_boxes(const ClumpState& cl) {
  const int nb = static_cast<int>(size());
#pragma omp parallel for schedule(static) if (nb > 512)
  for (int k = 0; k < nb; ++k) {
    const int c = clump[k];
    box[k] = {cl.pos[c], cl.quat[c] * principal[k], half_edges[k], rounding[k]};
  }
}

double BlockContacts::max_motion(const std::vector<char>* owned) const {
  const int nb = static_cast<int>(size());
  double m = 0;  // a max is exact in any order
#pragma omp parallel for schedule(static) reduction(max : m) if (nb > 512)
  for (int k = 0; k < nb; ++k) {
    if (owned && !(*owned)[clump[k]]) continue;
    // For unit quaternions, the rotation dq = q q_build^-1 turns a point at distance R from the
    // centre by the chord 2 R sin(angle / 2) = 2 R |vec(dq)|.
    const Quat dq = box[k].orientation * conj(q_build[k]);
    const double turn = 2 * bound[k] * std::sqrt(dq.x * dq.x + dq.y * dq.y + dq.z * dq.z);
    m = std::max(m, norm(box[k].centre - x_build[k]) + turn);
  }
  return m;
}

void BlockContacts::rebuild(const ClumpState& cl, const WallSet& ws, double t, double skin,
                            int num_materials, const std::vector<char>* owned,
                            const std::vector<char>* local) {
  const int nb = static_cast<int>(size());
  listed_.clear();
  double bmax = 0;
  for (int k = 0; k < nb; ++k) {
    bmax = std::max(bmax, bound[k]);
    if (!local || (*local)[clump[k]]) listed_.push_back(k);
  }
  std::vector<Vec3> centre(listed_.size());
  for (std::size_t i = 0; i < listed_.size(); ++i) centre[i] = box[listed_[i]].centre;
  cells.build(centre, 2 * bmax + skin);
  find_pairs(skin, owned);
  // Carry the springs by the key (a, b): both lists are sorted.
  const std::size_t np = new_a_.size(), no = pairs.size();
  SpringTable springs;
  springs.assign(np);
  std::size_t o = 0;
  auto key = [nb](std::int32_t a, std::int32_t b) { return static_cast<long long>(a) * nb + b; };
  for (std::size_t p = 0; p < np && o < no; ++p) {
    const long long kp = key(new_a_[p], new_b_[p]);
    while (o < no && key(pairs.a[o], pairs.b[o]) < kp) ++o;
    if (o < no && key(pairs.a[o], pairs.b[o]) == kp) springs.copy_from(p, pairs.springs, o);
  }
  pairs.a.swap(new_a_);
  pairs.b.swap(new_b_);
  pairs.springs = std::move(springs);
  pairs.f.assign(np, Vec3{});
  pairs.ta.assign(np, Vec3{});
  pairs.tb.assign(np, Vec3{});
  pairs.a_start.assign(nb + 1, 0);
  for (std::int32_t a : pairs.a) ++pairs.a_start[a + 1];
  for (int k = 0; k < nb; ++k) pairs.a_start[k + 1] += pairs.a_start[k];
  pair_constants(cl, num_materials);
  index_b_side();
  wall_candidates(ws, t, skin, owned);
  for (int k = 0; k < nb; ++k) x_build[k] = box[k].centre, q_build[k] = box[k].orientation;
}

/// Pairs of the listed blocks (cell-list items i are listed_[i]) into new_a_, new_b_ sorted by
/// (a, b) (fill_half_list: the same for any thread count). With
/// `owned`, a pair of two blocks that are not this rank's is left to their owners.
void BlockContacts::find_pairs(double skin, const std::vector<char>* owned) {
  auto visit = [&](int i, auto&& emit) {
    const int a = listed_[i];
    cells.for_each_near(i, [&](int j) {
      if (j <= i) return;
      const int b = listed_[j];
      if (owned && !(*owned)[clump[a]] && !(*owned)[clump[b]]) return;
      const double cut = bound[a] + bound[b] + skin;
      if (norm2(box[b].centre - box[a].centre) < cut * cut &&
          shape::gap_bound(box[a], box[b]) < skin)
        emit(j);
    });
  };
  fill_half_list(static_cast<int>(listed_.size()), visit, count_, new_a_, new_b_, 256);
  for (std::size_t p = 0; p < new_a_.size(); ++p)  // listed_ rises: the order is kept
    new_a_[p] = listed_[new_a_[p]], new_b_[p] = listed_[new_b_[p]];
}

void BlockContacts::pair_constants(const ClumpState& cl, int nm) {
  const std::size_t np = pairs.size();
  pairs.rstar.resize(np);
  pairs.mstar.resize(np);
  pairs.coef.resize(np);
  for (std::size_t p = 0; p < np; ++p) {
    const int a = pairs.a[p], b = pairs.b[p];
    const double ra = rounding[a], rb = rounding[b];
    const double ma = cl.mass[clump[a]], mb = cl.mass[clump[b]];
    pairs.rstar[p] = ra * rb / (ra + rb);
    pairs.mstar[p] = ma * mb / (ma + mb);
    pairs.coef[p] = static_cast<std::uint16_t>(material[a] * nm + material[b]);
  }
}

/// Per-block CSR of the pairs where it is b, in pair order (a fixed summation order).
void BlockContacts::index_b_side() {
  index_by_key(pairs.b, static_cast<int>(size()), pairs.b_start, pairs.b_entry, count_);
}

/// Wall candidates (bounding sphere within the skin); springs carried by (block, slot).
void BlockContacts::wall_candidates(const WallSet& ws, double t, double skin,
                                    const std::vector<char>* owned) {
  const int nb = static_cast<int>(size());
  const int nslot = static_cast<int>(ws.slots.size());
  const BlockWallContacts old = walls;
  walls.slot_start.assign(nb + 1, 0);
  walls.slot_entry.clear();
  for (int k = 0; k < nb; ++k) {
    for (int s = 0; s < nslot && (!owned || (*owned)[clump[k]]); ++s) {
      const Wall& w = ws.walls[ws.slots[s].wall];
      Vec3 n;
      if (w.active(t) &&
          detail::slot_gap(ws.slots[s], w.shift(t), box[k].centre, bound[k], n) < skin)
        walls.slot_entry.push_back(s);
    }
    walls.slot_start[k + 1] = static_cast<std::int32_t>(walls.slot_entry.size());
  }
  walls.springs.assign(walls.slot_entry.size());
  if (old.slot_start.size() != static_cast<std::size_t>(nb + 1)) return;
  for (int k = 0; k < nb; ++k) {
    int o = old.slot_start[k];
    for (int e = walls.slot_start[k]; e < walls.slot_start[k + 1]; ++e) {
      while (o < old.slot_start[k + 1] && old.slot_entry[o] < walls.slot_entry[e]) ++o;
      if (o < old.slot_start[k + 1] && old.slot_entry[o] == walls.slot_entry[e])
        walls.springs.copy_from(e, old.springs, o);
    }
  }
}

}  // namespace uwb::dem
