#pragma once
// Contact state of the flat-faced blocks (part of dem::System; docs/theory.md, "Flat-faced
// blocks"): the blocks (clumps of a rounded-box template), a cell list over their centres, the
// half list of block pairs (a < b, sorted) whose separating-axis gap bound is within the skin,
// each block's candidate wall slots, and the tangential springs of every contact point, keyed
// by (contact, feature id). Rebuilt when a block's surface may have moved skin/2 since the last
// build, by translation or rotation.
#include <cstdint>
#include <vector>

#include "uwblast/dem/block_shape.hpp"
#include "uwblast/dem/contact_list.hpp"

namespace uwb::dem {

/// The springs of a list of contacts: kSlots per contact, the first count[k] in use, each a
/// feature id and its tangential displacement.
struct SpringTable {
  static constexpr int kSlots = shape::kMaxContactPoints;
  std::vector<std::uint8_t> count;
  std::vector<std::uint32_t> feature;
  std::vector<Vec3> shear;
  std::size_t size() const { return count.size(); }
  void assign(std::size_t n) {
    count.assign(n, 0);
    feature.assign(n * kSlots, 0);
    shear.assign(n * kSlots, Vec3{});
  }
  /// The spring of feature f in contact k; zero for a new point.
  Vec3 find(std::size_t k, std::uint32_t f) const {
    for (int i = 0; i < count[k]; ++i)
      if (feature[k * kSlots + i] == f) return shear[k * kSlots + i];
    return {};
  }
  /// Contact `to` takes the springs of contact k of `from`.
  void copy_from(std::size_t to, const SpringTable& from, std::size_t k);
};

struct BlockPairs {
  std::vector<std::int32_t> a, b;    // block indices, a < b, sorted by (a, b)
  std::vector<std::uint16_t> coef;   // material pair index
  std::vector<double> rstar, mstar;  // r_a r_b / (r_a + r_b); m_a m_b / (m_a + m_b)
  SpringTable springs;
  std::vector<Vec3> f, ta, tb;                 // force on b (a gets -f), torques about the centres
  std::vector<std::int32_t> a_start;           // pairs of block a: [a_start[a], a_start[a+1])
  std::vector<std::int32_t> b_start, b_entry;  // CSR of the pairs where a block is b
  std::size_t size() const { return a.size(); }
};

struct BlockWallContacts {
  std::vector<std::int32_t> slot_start, slot_entry;  // per block: CSR of candidate slots
  SpringTable springs;                               // per entry
};

struct BlockContacts {
  // Per block: its clump, shape (half-edges, rounding, material), bounding radius, template
  // principal frame; the pose now (`box`, from the clump) and at the last build.
  std::vector<std::int32_t> clump;
  std::vector<std::int32_t> block_of;  // per clump: its block, or -1
  std::vector<Vec3> half_edges;
  std::vector<double> rounding, bound;
  std::vector<int> material;
  std::vector<Quat> principal;
  std::vector<shape::RoundedBox> box;
  std::vector<Vec3> x_build;
  std::vector<Quat> q_build;
  std::vector<double> wall_power;  // by the moving walls, per block (W)
  CellList cells;
  BlockPairs pairs;
  BlockWallContacts walls;

  std::size_t size() const { return clump.size(); }
  /// Registers clump c (every clump is added here: block_of stays -1 for a sphere clump).
  void add_clump(int c, const Template& t, const Quat& principal_frame);
  /// The blocks' poses from their clumps (principal frame -> template frame).
  void update_boxes(const ClumpState& cl);
  /// The largest distance a block's surface can have moved since the last build (translation
  /// + the chord 2 R sin(angle / 2) of its rotation at its bounding radius R).
  /// With `owned` (per clump, over MPI ranks): of a rank's own blocks only.
  double max_motion(const std::vector<char>* owned = nullptr) const;
  /// The lists for the current poses (update_boxes first); springs carried by their keys. Over
  /// MPI ranks (masks per clump): the pairs of the `local` blocks with at least one `owned`, and
  /// the walls of the owned blocks, in the order of the whole list.
  void rebuild(const ClumpState& cl, const WallSet& ws, double t, double skin, int num_materials,
               const std::vector<char>* owned = nullptr, const std::vector<char>* local = nullptr);
  /// Checkpoint of the evolving arrays (the per-block constants come from add_clump).
  void save(checkpoint::Writer& w, const std::string& prefix) const;
  void load(const checkpoint::Reader& r, const std::string& prefix, std::size_t num_slots,
            bool prepared);

 private:
  void find_pairs(double skin, const std::vector<char>* owned);
  void pair_constants(const ClumpState& cl, int num_materials);
  void index_b_side();
  void wall_candidates(const WallSet& ws, double t, double skin, const std::vector<char>* owned);
  std::vector<std::int32_t> count_, new_a_, new_b_, listed_;  // scratch; listed_: local blocks
};

/// One contact point of a block as the force pass sees it (for checks and output).
struct BlockPointForce {
  Vec3 point, normal;  // normal: from the block into the other body
  double depth = 0, weight = 0;
  Vec3 force;      // on the block
  int other = -1;  // the other clump, or -1 - wall index for a wall
};

}  // namespace uwb::dem
