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
  const int ns = static_cast<int>(num_spheres());
  const double skin = params_.skin;
  // --- cell list over the bounding box of the spheres
  Vec3 lo{1e300, 1e300, 1e300}, hi{-1e300, -1e300, -1e300};
  double rmax = 0;
  for (int s = 0; s < ns; ++s) {
    const Vec3 x = sph_x_[s];
    lo = {std::min(lo.x, x.x), std::min(lo.y, x.y), std::min(lo.z, x.z)};
    hi = {std::max(hi.x, x.x), std::max(hi.y, x.y), std::max(hi.z, x.z)};
    rmax = std::max(rmax, sph_r_[s]);
  }
  if (!std::isfinite(lo.x + lo.y + lo.z + hi.x + hi.y + hi.z))
    throw Error("DEM: a sphere position is not finite (the run blew up)");
  double h = 2 * rmax + skin;
  int nx, ny, nz;
  for (;;) {  // cap the cell count (a few far-flung spheres must not make a huge grid)
    nx = static_cast<int>((hi.x - lo.x) / h) + 1;
    ny = static_cast<int>((hi.y - lo.y) / h) + 1;
    nz = static_cast<int>((hi.z - lo.z) / h) + 1;
    if (static_cast<double>(nx) * ny * nz <= 2.0 * ns + 64) break;
    h *= 1.26;
  }
  const int ncell = nx * ny * nz;
  sph_cell_.resize(ns);
  cell_start_.assign(ncell + 1, 0);
  for (int s = 0; s < ns; ++s) {
    const Vec3 x = sph_x_[s];
    const int ix = std::min(nx - 1, static_cast<int>((x.x - lo.x) / h));
    const int iy = std::min(ny - 1, static_cast<int>((x.y - lo.y) / h));
    const int iz = std::min(nz - 1, static_cast<int>((x.z - lo.z) / h));
    sph_cell_[s] = ix + nx * (iy + ny * iz);
    ++cell_start_[sph_cell_[s] + 1];
  }
  for (int c = 0; c < ncell; ++c) cell_start_[c + 1] += cell_start_[c];
  cell_items_.resize(ns);
  count_.assign(ncell, 0);
  for (int s = 0; s < ns; ++s) cell_items_[cell_start_[sph_cell_[s]] + count_[sph_cell_[s]]++] = s;

  // --- pairs: count, prefix sum, fill (each sphere i writes its own segment: deterministic)
  auto visit = [&](int i, auto&& emit) {
    const Vec3 xi = sph_x_[i];
    const int ci = sph_cell_[i];
    const int ix = ci % nx, iy = (ci / nx) % ny, iz = ci / (nx * ny);
    const int clump = sph_clump_[i];
    for (int dz = -1; dz <= 1; ++dz) {
      const int z = iz + dz;
      if (z < 0 || z >= nz) continue;
      for (int dy = -1; dy <= 1; ++dy) {
        const int y = iy + dy;
        if (y < 0 || y >= ny) continue;
        for (int dx = -1; dx <= 1; ++dx) {
          const int x = ix + dx;
          if (x < 0 || x >= nx) continue;
          const int cell = x + nx * (y + ny * z);
          for (int k = cell_start_[cell]; k < cell_start_[cell + 1]; ++k) {
            const int j = cell_items_[k];
            if (j <= i || sph_clump_[j] == clump) continue;
            const double cut = sph_r_[i] + sph_r_[j] + skin;
            if (norm2(sph_x_[j] - xi) < cut * cut) emit(j);
          }
        }
      }
    }
  };
  count_.assign(ns + 1, 0);
#pragma omp parallel for schedule(dynamic, 256) if (ns > 512)
  for (int i = 0; i < ns; ++i) {
    int k = 0;
    visit(i, [&](int) { ++k; });
    count_[i + 1] = k;
  }
  for (int i = 0; i < ns; ++i) count_[i + 1] += count_[i];
  const int np = count_[ns];
  new_i_.resize(np);
  new_j_.resize(np);
#pragma omp parallel for schedule(dynamic, 256) if (ns > 512)
  for (int i = 0; i < ns; ++i) {
    int k = count_[i];
    visit(i, [&](int j) { new_i_[k] = i, new_j_[k] = j, ++k; });
    std::sort(new_j_.begin() + count_[i], new_j_.begin() + count_[i + 1]);
  }

  // --- carry the tangential history over: both lists are sorted by (i, j)
  new_shear_.assign(np, Vec3{});
  {
    std::size_t o = 0;
    const std::size_t no = pair_i_.size();
    for (int p = 0; p < np && o < no; ++p) {
      const long long key = static_cast<long long>(new_i_[p]) * ns + new_j_[p];
      while (o < no && static_cast<long long>(pair_i_[o]) * ns + pair_j_[o] < key) ++o;
      if (o < no && static_cast<long long>(pair_i_[o]) * ns + pair_j_[o] == key)
        new_shear_[p] = pair_shear_[o];
    }
  }
  pair_i_.swap(new_i_);
  pair_j_.swap(new_j_);
  pair_shear_.swap(new_shear_);
  pair_f_.assign(np, Vec3{});
  pair_tj_.assign(np, Vec3{});
  sph_ipair_start_.assign(count_.begin(), count_.begin() + ns + 1);
  pair_rsum_.resize(np);
  pair_rstar_.resize(np);
  pair_sqrt_mstar_.resize(np);
  pair_coef_.resize(np);
  const int nm = static_cast<int>(materials_.size());
  for (int p = 0; p < np; ++p) {
    const int i = pair_i_[p], j = pair_j_[p];
    const double ri = sph_r_[i], rj = sph_r_[j];
    const double mi = mass_[sph_clump_[i]], mj = mass_[sph_clump_[j]];
    pair_rsum_[p] = ri + rj;
    pair_rstar_[p] = ri * rj / (ri + rj);
    pair_sqrt_mstar_[p] = std::sqrt(mi * mj / (mi + mj));
    pair_coef_[p] = static_cast<std::uint16_t>(sph_mat_[i] * nm + sph_mat_[j]);
  }

  // --- per-sphere CSR of the pairs where it is j, in pair order (fixed summation order)
  std::vector<std::int32_t>& start = sph_jpair_start_;
  start.assign(ns + 1, 0);
  for (int p = 0; p < np; ++p) ++start[pair_j_[p] + 1];
  for (int s = 0; s < ns; ++s) start[s + 1] += start[s];
  sph_jpair_entry_.resize(np);
  count_.assign(ns, 0);
  for (int p = 0; p < np; ++p) {
    const int j = pair_j_[p];
    sph_jpair_entry_[start[j] + count_[j]++] = p;
  }

  // --- wall candidates (gap below the skin), and history only for them
  const int nslot = static_cast<int>(slots_.size());
  sph_slot_start_.assign(ns + 1, 0);
  sph_slot_entry_.clear();
  std::vector<char> cand(static_cast<std::size_t>(nslot) * ns, 0);
  for (int s = 0; s < ns; ++s) {
    for (int k = 0; k < nslot; ++k) {
      const Wall& w = walls_[slots_[k].wall];
      if (!w.active(time_)) continue;
      Vec3 n;
      if (detail::slot_gap(slots_[k], w.shift(time_), sph_x_[s], sph_r_[s], n) < skin) {
        sph_slot_entry_.push_back(k);
        cand[static_cast<std::size_t>(k) * ns + s] = 1;
      }
    }
    sph_slot_start_[s + 1] = static_cast<int>(sph_slot_entry_.size());
  }
  for (std::size_t k = 0; k < cand.size(); ++k)
    if (!cand[k]) wall_shear_[k] = Vec3{};

  sph_x_build_ = sph_x_;
  wall_build_time_ = time_;
}

}  // namespace uwb::dem
