#pragma once
// Contact detection state (part of dem::System): a cell list over the spheres, the Verlet list
// of sphere pairs within the skin (half list, i < j, never two spheres of one clump, sorted by
// (i, j)) with the tangential history, and each sphere's candidate wall slots with theirs.
#include <omp.h>

#include <algorithm>
#include <cstdint>
#include <vector>

#include "uwblast/core/checkpoint.hpp"
#include "uwblast/core/vec3.hpp"
#include "uwblast/dem/clump_state.hpp"
#include "uwblast/dem/wall_set.hpp"

namespace uwb::dem {

/// Uniform cells over the bounding box of the spheres. Counts and indices are computed in
/// floating point and capped before any conversion to int, so no extent can overflow them.
struct CellList {
  Vec3 lo;
  double h = 0;  // cell edge (m)
  int nx = 0, ny = 0, nz = 0;
  std::vector<std::int32_t> start, items, cell_of;  // CSR of the spheres per cell; each one's cell
  std::vector<std::int32_t> fill_count;             // scratch
  /// At most 2 n + 64 cells of edge >= min_edge over the points x (finite, spanning less than
  /// the largest double: the caller checks).
  void build(const std::vector<Vec3>& x, double min_edge);
  int cell_index(int ix, int iy, int iz) const { return ix + nx * (iy + ny * iz); }
  /// Calls f(j) for every item j in the 27 cells around item i's cell.
  template <class F>
  void for_each_near(int i, F&& f) const {
    const int ci = cell_of[i];
    const int ix = ci % nx, iy = (ci / nx) % ny, iz = ci / (nx * ny);
    for (int z = std::max(iz - 1, 0); z <= std::min(iz + 1, nz - 1); ++z)
      for (int y = std::max(iy - 1, 0); y <= std::min(iy + 1, ny - 1); ++y)
        for (int x = std::max(ix - 1, 0); x <= std::min(ix + 1, nx - 1); ++x) {
          const int cell = cell_index(x, y, z);
          for (int k = start[cell]; k < start[cell + 1]; ++k) f(items[k]);
        }
  }
};

/// A half list of n items from visit(i, emit), which calls emit(j) for each neighbour j > i, in
/// one pass (the distance tests are the cost): each thread lists one contiguous range of i
/// (static schedule) into its own buffers, each i's segment sorted by j, and the buffers are
/// joined in thread order, so the list is sorted by (i, j) for any thread count. Parallel when
/// n > min_parallel. count: the segment starts (n + 1).
template <class Visit>
void fill_half_list(int n, Visit&& visit, std::vector<std::int32_t>& count,
                    std::vector<std::int32_t>& new_i, std::vector<std::int32_t>& new_j,
                    int min_parallel) {
  std::vector<std::vector<std::int32_t>> part_i(1), part_j(1);
#pragma omp parallel if (n > min_parallel)
  {
#pragma omp single
    part_i.resize(omp_get_num_threads()), part_j.resize(omp_get_num_threads());
    std::vector<std::int32_t>& pi = part_i[omp_get_thread_num()];
    std::vector<std::int32_t>& pj = part_j[omp_get_thread_num()];
#pragma omp for schedule(static)
    for (int i = 0; i < n; ++i) {
      const std::size_t first = pj.size();
      visit(i, [&](int j) { pj.push_back(j); });
      std::sort(pj.begin() + first, pj.end());
      pi.resize(pj.size(), i);
    }
  }
  if (part_i.size() == 1) {
    new_i.swap(part_i[0]), new_j.swap(part_j[0]);
  } else {
    new_i.clear(), new_j.clear();
    for (std::size_t t = 0; t < part_i.size(); ++t) {
      new_i.insert(new_i.end(), part_i[t].begin(), part_i[t].end());
      new_j.insert(new_j.end(), part_j[t].begin(), part_j[t].end());
    }
  }
  count.assign(n + 1, 0);
  for (std::int32_t i : new_i) ++count[i + 1];
  for (int i = 0; i < n; ++i) count[i + 1] += count[i];
}

/// CSR by key: entry[start[k] .. start[k+1]) are the indices p with key[p] = k, in index order
/// (a fixed summation order). count is scratch.
void index_by_key(const std::vector<std::int32_t>& key, int num_keys,
                  std::vector<std::int32_t>& start, std::vector<std::int32_t>& entry,
                  std::vector<std::int32_t>& count);

struct PairList {
  std::vector<std::int32_t> i, j;
  std::vector<std::uint16_t> coef;  // material pair index a * n + b
  std::vector<double> rsum, rstar, sqrt_mstar;
  std::vector<Vec3> shear, f, tj;     // history; force and torque on j (i gets its share at once)
  std::vector<std::int32_t> i_start;  // pairs of sphere i: [i_start[i], i_start[i+1])
  std::vector<std::int32_t> j_start, j_entry;  // CSR of the pairs where a sphere is j
  std::size_t size() const { return i.size(); }
};

/// Wall candidates per sphere (CSR of slot ids) and the tangential history [slot][sphere].
struct WallContacts {
  std::vector<std::int32_t> slot_start, slot_entry;
  std::vector<Vec3> shear;
  bool built(std::size_t num_spheres) const { return slot_start.size() == num_spheres + 1; }
};

struct ContactList {
  CellList cells;
  PairList pairs;
  WallContacts walls;
  // Rebuild scratch (kept to avoid allocation).
  std::vector<std::int32_t> count, new_i, new_j;
  std::vector<Vec3> new_shear;

  /// Checkpoint of the lists and their history (the cell list and the scratch are rebuilt
  /// from scratch at every rebuild: not saved).
  void save(checkpoint::Writer& w, const std::string& prefix) const;
  void load(const checkpoint::Reader& r, const std::string& prefix, std::size_t num_spheres,
            std::size_t num_slots, bool prepared);

  /// The lists for the current sphere positions; the tangential history travels with the pair
  /// key (i, j) and the (slot, sphere) key.
  void rebuild(const SphereState& sp, const std::vector<double>& clump_mass, const WallSet& ws,
               double t, double skin, int num_materials);

 private:
  void find_pairs(const SphereState& sp, double skin);
  void carry_history(int num_spheres);
  void pair_constants(const SphereState& sp, const std::vector<double>& clump_mass,
                      int num_materials);
  void index_j_side(int num_spheres);
  void wall_candidates(const SphereState& sp, const WallSet& ws, double t, double skin);
};

}  // namespace uwb::dem
