// The flat-faced blocks' contacts for output and checks (not in the time loop): the elastic
// energy of their springs, the count of touching contacts and each contact point's force.
#include "block_law.hpp"
#include "contact_law.hpp"
#include "uwblast/dem/system.hpp"

namespace uwb::dem {

namespace {

/// Calls f(manifold, coef index, R*, springs, contact index, other clump or -1 - wall, sign)
/// for every touching contact of the blocks (pairs with block k as a or b when k >= 0, else
/// every pair; then the walls of block k, or of every block). With `owned` (over MPI ranks),
/// the pairs whose block a is this rank's and the walls of its blocks: each contact once.
template <class F>
void each_contact(const BlockContacts& bc, const WallSet& ws, double t, int nm, int only,
                  const std::vector<char>* owned, F&& f) {
  const BlockPairs& pl = bc.pairs;
  for (std::size_t p = 0; p < pl.size(); ++p) {
    const int a = pl.a[p], b = pl.b[p];
    if (only >= 0 && a != only && b != only) continue;
    if (owned && !(*owned)[bc.clump[a]]) continue;
    shape::Manifold m;
    if (shape::collide(bc.box[a], bc.box[b], m) == 0) continue;
    // Seen from block `only` when it is b: the other is a, the normals point to it.
    const bool from_b = only >= 0 && b == only;
    f(m, pl.coef[p], pl.rstar[p], pl.springs, p, bc.clump[from_b ? a : b], from_b ? -1.0 : 1.0);
  }
  const BlockWallContacts& wc = bc.walls;
  for (int k = 0; k < static_cast<int>(bc.size()); ++k) {
    if ((only >= 0 && k != only) || (owned && !(*owned)[bc.clump[k]])) continue;
    for (int e = wc.slot_start[k]; e < wc.slot_start[k + 1]; ++e) {
      const WallSlot& sl = ws.slots[wc.slot_entry[e]];
      const Wall& w = ws.walls[sl.wall];
      shape::Manifold m;
      if (!w.active(t) || block_law::collide_slot(sl, w.shift(t), bc.box[k], m) == 0) continue;
      f(m, bc.material[k] * nm + w.material, bc.rounding[k], wc.springs, e, -1 - sl.wall, 1.0);
    }
  }
}

}  // namespace

ExactSum System::block_elastic_energy() const {
  ExactSum e;
  if (blocks_.size() == 0 || blocks_.walls.slot_start.size() != blocks_.size() + 1) return e;
  const int nm = static_cast<int>(materials_.size());
  std::visit(
      [&](const auto& normal, const auto& tangential) {
        auto energy =
            law::elastic_energy<std::decay_t<decltype(normal)>, std::decay_t<decltype(tangential)>>;
        each_contact(blocks_, walls_, time_, nm, -1, owned_mask(),
                     [&](const shape::Manifold& m, int coef, double rstar, const SpringTable& sp,
                         std::size_t k, int, double) {
                       for (int i = 0; i < m.count; ++i) {
                         const shape::ContactPoint& pt = m.points[i];
                         e.add(energy(materials_.coefs[coef], pt.depth,
                                      pt.weight * pt.weight * rstar, sp.find(k, pt.feature)));
                       }
                     });
      },
      laws_->normal, laws_->tangential);
  return e;
}

std::size_t System::num_block_contacts() const {
  if (blocks_.size() == 0 || blocks_.walls.slot_start.size() != blocks_.size() + 1) return 0;
  std::size_t n = 0;
  each_contact(blocks_, walls_, time_, static_cast<int>(materials_.size()), -1, owned_mask(),
               [&](const shape::Manifold&, int, double, const SpringTable&, std::size_t, int,
                   double) { ++n; });
  return n;
}

std::vector<BlockPointForce> System::block_contact_points(int c) const {
  std::vector<BlockPointForce> out;
  const int k = c >= 0 && c < static_cast<int>(num_clumps()) ? blocks_.block_of[c] : -1;
  if (k < 0 || blocks_.walls.slot_start.size() != blocks_.size() + 1) return out;
  const int nm = static_cast<int>(materials_.size());
  const block_law::Body self{cl_.pos[c], cl_.vel[c], cl_.omega[c]};
  std::visit(
      [&](const auto& normal, const auto& tangential) {
        using L = law::Law<std::decay_t<decltype(normal)>, std::decay_t<decltype(tangential)>,
                           law::NoRolling>;
        each_contact(blocks_, walls_, time_, nm, k, nullptr,
                     [&](const shape::Manifold& m, int coef, double rstar, const SpringTable& sp,
                         std::size_t e, int other, double sign) {
                       // The force on this block, as the force pass computes it (no step: dt = 0).
                       // sign: +1 when the manifold's normals point from this block to the other
                       // body.
                       block_law::Body them{self.x, {}, {}};
                       double mstar = cl_.mass[c];
                       if (other >= 0) {
                         them = {cl_.pos[other], cl_.vel[other], cl_.omega[other]};
                         mstar = cl_.mass[c] * cl_.mass[other] / (cl_.mass[c] + cl_.mass[other]);
                       } else {
                         them.v = walls_.walls[-1 - other].velocity_at(time_);
                       }
                       block_law::NextSprings next;
                       Vec3 ta, tb, f[SpringTable::kSlots];
                       // The other body is side a, this block side b: the normals must point from a
                       // to b.
                       block_law::manifold_force<L>(materials_.coefs[coef], m, -sign, rstar, mstar,
                                                    them, self, 0.0, sp, e, next, ta, tb, f);
                       for (int i = 0; i < m.count; ++i)
                         out.push_back({m.points[i].point, sign * m.points[i].normal,
                                        m.points[i].depth, m.points[i].weight, f[i], other});
                     });
      },
      laws_->normal, laws_->tangential);
  return out;
}

}  // namespace uwb::dem
