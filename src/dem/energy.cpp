// The energy budget and the contact count, for output and checks (not in the time loop).
#include "contact_law.hpp"
#include "distribution.hpp"
#include "uwblast/dem/system.hpp"
#include "walls.hpp"

namespace uwb::dem {

std::size_t System::num_contacts() const {
  std::size_t k = 0;
  const PairList& pl = contacts_.pairs;
  const WallContacts& wc = contacts_.walls;
  if (!wc.built(num_spheres())) return k;  // not prepared yet
  for (std::size_t p = 0; p < pl.size(); ++p)
    if (norm2(sp_.x[pl.j[p]] - sp_.x[pl.i[p]]) < pl.rsum[p] * pl.rsum[p]) ++k;
  const int ns = static_cast<int>(num_spheres());
  for (int s = 0; s < ns; ++s)
    for (int k2 = wc.slot_start[s]; k2 < wc.slot_start[s + 1]; ++k2) {
      const WallSlot& sl = walls_.slots[wc.slot_entry[k2]];
      const Wall& w = walls_.walls[sl.wall];
      Vec3 n;
      if (w.active(time_) && detail::slot_gap(sl, w.shift(time_), sp_.x[s], sp_.radius[s], n) < 0)
        ++k;
    }
  k += num_block_contacts();
  return ranks_ ? std::size_t(ranks_->comm.sum(static_cast<long long>(k))) : k;
}

Energies System::energies() const {
  Energies e;
  const PairList& pl = contacts_.pairs;
  const WallContacts& wc = contacts_.walls;
  if (!wc.built(num_spheres())) return e;  // not prepared yet
  // Exact sums over this rank's own blocks, reduced over the ranks: the one-rank bits.
  ExactSum kin, rot, pot, elastic = block_elastic_energy();
  elastic.add(bond_elastic_energy());
  const int n = static_cast<int>(num_clumps());
  for (int c = 0; c < n; ++c) {
    if (!owns(c)) continue;
    kin.add(0.5 * cl_.mass[c] * norm2(cl_.vel[c]));
    rot.add(0.5 * dot(cl_.ang_mom[c], cl_.omega[c]));
    pot.add(-cl_.mass[c] * dot(params_.gravity, cl_.pos[c]));
  }
  const int ns = static_cast<int>(num_spheres());
  const int nm = static_cast<int>(materials_.size());
  const auto& coefs = materials_.coefs;
  // The elastic energy of the chosen normal and tangential laws (one dispatch for the sum).
  std::visit(
      [&](const auto& normal, const auto& tangential) {
        auto energy =
            law::elastic_energy<std::decay_t<decltype(normal)>, std::decay_t<decltype(tangential)>>;
        for (std::size_t p = 0; p < pl.size(); ++p) {
          const double dist = norm(sp_.x[pl.j[p]] - sp_.x[pl.i[p]]);
          if (dist < pl.rsum[p])
            elastic.add(energy(coefs[pl.coef[p]], pl.rsum[p] - dist, pl.rstar[p], pl.shear[p]));
        }
        for (int s = 0; s < ns; ++s)
          for (int k = wc.slot_start[s]; k < wc.slot_start[s + 1]; ++k) {
            const int slot = wc.slot_entry[k];
            const WallSlot& sl = walls_.slots[slot];
            const Wall& w = walls_.walls[sl.wall];
            Vec3 nn;
            const double gap = detail::slot_gap(sl, w.shift(time_), sp_.x[s], sp_.radius[s], nn);
            if (w.active(time_) && gap < 0)
              elastic.add(energy(coefs[sp_.material[s] * nm + w.material], -gap, sp_.radius[s],
                                 wc.shear[static_cast<std::size_t>(slot) * ns + s]));
          }
      },
      laws_->normal, laws_->tangential);
  const std::vector<ExactSum> parts{kin, rot, pot, elastic, work_in_};
  std::vector<double> v;
  if (ranks_) {
    v = ranks_->comm.sum(parts);
  } else {
    for (const ExactSum& x : parts) v.push_back(x.value());
  }
  e.kinetic_translational = v[0], e.kinetic_rotational = v[1], e.potential = v[2];
  e.elastic = v[3], e.work_in = v[4];
  e.dissipated = e.work_in - (e.total() - energy0_);
  return e;
}

}  // namespace uwb::dem
