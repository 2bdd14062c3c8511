// Contact detection: a cell list over the spheres and a Verlet list of sphere pairs (half list,
// i < j, never two spheres of one clump) within the skin, rebuilt only when a sphere (or a
// wall) has moved more than skin/2 since the last build. The tangential history travels with
// the pair key (i, j) across rebuilds.
#include <algorithm>
#include <cmath>

#include "uwblast/core/error.hpp"
#include "uwblast/dem/system.hpp"
#include "walls.hpp"

namespace uwb::dem {

void System::rebuild() {
  ++rebuilds_;
  // A clump that blew up (a far-flung position) stops the run here, before the cell list is
  // sized from the spheres' extent.
  const int lost = first_bad_clump(first_lost_clump());
  if (lost >= 0) fail(lost);
  if (ranks_) {
    relist_ranks();  // new owners and ghosts: their poses into the boxes
    blocks_.update_boxes(cl_);
  }
  contacts_.rebuild(sp_, cl_.mass, walls_, time_, params_.skin,
                    static_cast<int>(materials_.size()));
  if (blocks_.size() > 0)
    blocks_.rebuild(cl_, walls_, time_, params_.skin, static_cast<int>(materials_.size()),
                    owned_mask(), local_mask());
  if (ranks_) {
    apply_received_springs();
    sleep_.list_awake(sleeping(), owned_mask());
  }
  sp_.x_build = sp_.x;
  walls_.build_time = time_;
}

void CellList::build(const std::vector<Vec3>& x, double min_edge) {
  const int ns = static_cast<int>(x.size());
  if (ns == 0) {  // no spheres (a system of blocks): one empty cell
    lo = {}, h = min_edge, nx = ny = nz = 1;
    cell_of.clear(), items.clear(), start.assign(2, 0);
    return;
  }
  lo = {1e300, 1e300, 1e300};
  Vec3 hi{-1e300, -1e300, -1e300};
  for (const Vec3& p : x) {
    lo = {std::min(lo.x, p.x), std::min(lo.y, p.y), std::min(lo.z, p.z)};
    hi = {std::max(hi.x, p.x), std::max(hi.y, p.y), std::max(hi.z, p.z)};
  }
  const Vec3 extent = hi - lo;
  if (!std::isfinite(extent.x + extent.y + extent.z))
    throw Error("DEM: the sphere positions are not finite or span more than 1e308 m");
  // Cap the cell count (a few far-flung spheres must not make a huge grid). In double: an
  // extent of 1e20 m makes 1e22 cells along an axis before the cap.
  h = min_edge;
  const double max_cells = 2.0 * ns + 64;
  double cx, cy, cz;
  for (;;) {
    cx = std::floor(extent.x / h) + 1, cy = std::floor(extent.y / h) + 1;
    cz = std::floor(extent.z / h) + 1;
    if (cx * cy * cz <= max_cells) break;
    h *= 1.26;
  }
  nx = static_cast<int>(cx), ny = static_cast<int>(cy), nz = static_cast<int>(cz);
  const int ncell = nx * ny * nz;
  cell_of.resize(ns);
  start.assign(ncell + 1, 0);
  for (int s = 0; s < ns; ++s) {
    // (x - lo) / h < n by the cap, so each index fits an int before the clamp.
    const int ix = std::min(nx - 1, static_cast<int>((x[s].x - lo.x) / h));
    const int iy = std::min(ny - 1, static_cast<int>((x[s].y - lo.y) / h));
    const int iz = std::min(nz - 1, static_cast<int>((x[s].z - lo.z) / h));
    cell_of[s] = cell_index(ix, iy, iz);
    ++start[cell_of[s] + 1];
  }
  for (int c = 0; c < ncell; ++c) start[c + 1] += start[c];
  items.resize(ns);
  fill_count.assign(ncell, 0);
  for (int s = 0; s < ns; ++s) items[start[cell_of[s]] + fill_count[cell_of[s]]++] = s;
}

void ContactList::rebuild(const SphereState& sp, const std::vector<double>& clump_mass,
                          const WallSet& ws, double t, double skin, int num_materials) {
  double rmax = 0;
  for (double r : sp.radius) rmax = std::max(rmax, r);
  cells.build(sp.x, 2 * rmax + skin);
  find_pairs(sp, skin);
  carry_history(static_cast<int>(sp.size()));
  pair_constants(sp, clump_mass, num_materials);
  index_j_side(static_cast<int>(sp.size()));
  wall_candidates(sp, ws, t, skin);
}

/// Pairs (fill_half_list: sorted, the same for any thread count). The new list is in new_i, new_j,
/// sorted by (i, j); count holds the segment starts.
void ContactList::find_pairs(const SphereState& sp, double skin) {
  auto visit = [&](int i, auto&& emit) {
    const Vec3 xi = sp.x[i];
    const int clump = sp.clump[i];
    cells.for_each_near(i, [&](int j) {
      if (j <= i || sp.clump[j] == clump) return;
      const double cut = sp.radius[i] + sp.radius[j] + skin;
      if (norm2(sp.x[j] - xi) < cut * cut) emit(j);
    });
  };
  fill_half_list(static_cast<int>(sp.size()), visit, count, new_i, new_j, 512);
}

/// Carries the tangential history over (both lists are sorted by (i, j)) and swaps the new list
/// in.
void ContactList::carry_history(int ns) {
  const int np = static_cast<int>(new_i.size());
  new_shear.assign(np, Vec3{});
  std::size_t o = 0;
  const std::size_t no = pairs.size();
  for (int p = 0; p < np && o < no; ++p) {
    const long long key = static_cast<long long>(new_i[p]) * ns + new_j[p];
    while (o < no && static_cast<long long>(pairs.i[o]) * ns + pairs.j[o] < key) ++o;
    if (o < no && static_cast<long long>(pairs.i[o]) * ns + pairs.j[o] == key)
      new_shear[p] = pairs.shear[o];
  }
  pairs.i.swap(new_i);
  pairs.j.swap(new_j);
  pairs.shear.swap(new_shear);
  pairs.f.assign(np, Vec3{});
  pairs.tj.assign(np, Vec3{});
  pairs.i_start.assign(count.begin(), count.begin() + ns + 1);
}

void ContactList::pair_constants(const SphereState& sp, const std::vector<double>& clump_mass,
                                 int nm) {
  const std::size_t np = pairs.size();
  pairs.rsum.resize(np);
  pairs.rstar.resize(np);
  pairs.sqrt_mstar.resize(np);
  pairs.coef.resize(np);
  for (std::size_t p = 0; p < np; ++p) {
    const int i = pairs.i[p], j = pairs.j[p];
    const double ri = sp.radius[i], rj = sp.radius[j];
    const double mi = clump_mass[sp.clump[i]], mj = clump_mass[sp.clump[j]];
    pairs.rsum[p] = ri + rj;
    pairs.rstar[p] = ri * rj / (ri + rj);
    pairs.sqrt_mstar[p] = std::sqrt(mi * mj / (mi + mj));
    pairs.coef[p] = static_cast<std::uint16_t>(sp.material[i] * nm + sp.material[j]);
  }
}

void index_by_key(const std::vector<std::int32_t>& key, int nk, std::vector<std::int32_t>& start,
                  std::vector<std::int32_t>& entry, std::vector<std::int32_t>& count) {
  const int n = static_cast<int>(key.size());
  start.assign(nk + 1, 0);
  for (int p = 0; p < n; ++p) ++start[key[p] + 1];
  for (int k = 0; k < nk; ++k) start[k + 1] += start[k];
  entry.resize(n);
  count.assign(nk, 0);
  for (int p = 0; p < n; ++p) entry[start[key[p]] + count[key[p]]++] = p;
}

/// Per-sphere CSR of the pairs where it is j, in pair order (fixed summation order).
void ContactList::index_j_side(int ns) {
  index_by_key(pairs.j, ns, pairs.j_start, pairs.j_entry, count);
}

/// Wall candidates (gap below the skin), and history only for them.
void ContactList::wall_candidates(const SphereState& sp, const WallSet& ws, double t, double skin) {
  const int ns = static_cast<int>(sp.size());
  const int nslot = static_cast<int>(ws.slots.size());
  walls.slot_start.assign(ns + 1, 0);
  walls.slot_entry.clear();
  std::vector<char> cand(static_cast<std::size_t>(nslot) * ns, 0);
  for (int s = 0; s < ns; ++s) {
    for (int k = 0; k < nslot; ++k) {
      const Wall& w = ws.walls[ws.slots[k].wall];
      if (!w.active(t)) continue;
      Vec3 n;
      if (detail::slot_gap(ws.slots[k], w.shift(t), sp.x[s], sp.radius[s], n) < skin) {
        walls.slot_entry.push_back(k);
        cand[static_cast<std::size_t>(k) * ns + s] = 1;
      }
    }
    walls.slot_start[s + 1] = static_cast<int>(walls.slot_entry.size());
  }
  for (std::size_t k = 0; k < cand.size(); ++k)
    if (!cand[k]) walls.shear[k] = Vec3{};
}

}  // namespace uwb::dem
