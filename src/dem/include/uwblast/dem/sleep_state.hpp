#pragma once
// Sleeping clumps (dem::Params::sleep_speed > 0): which clumps are frozen, which are integrated
// this step, and the wake requests of the force pass (part of dem::System).
#include <cstddef>
#include <vector>

#include "uwblast/core/checkpoint.hpp"
#include "uwblast/core/vec3.hpp"

namespace uwb::dem {

struct SleepStats {
  long long sleeps = 0, wakes_by_contact = 0, wakes_by_load = 0;
};

struct SleepState {
  // Per clump: asleep, wake request (1: touched by a moving clump, 2: its load changed; set by
  // the force pass, applied at the end of the step), time spent below sleep_speed, |v| + |w|
  // r_rim at the last step, r_rim, and the external load at the time it fell asleep.
  std::vector<char> asleep, wake;
  std::vector<double> quiet, motion, rim;
  std::vector<Vec3> f_sleep, t_sleep;
  std::vector<int> awake;  // the clumps to integrate this step, in index order
  std::size_t n_asleep = 0;
  SleepStats stats;
  std::vector<std::vector<int>> wake_lists;  // per thread: sleepers touched by a moving clump

  void add(double rim_radius);
  /// Checkpoint of the evolving state (src/dem/checkpoint.cpp); load checks the sizes.
  void save(checkpoint::Writer& w, const std::string& prefix) const;
  void load(const checkpoint::Reader& r, const std::string& prefix);
  void wake_clump(int c);
  void wake_all();
  std::size_t num_asleep() const;
  /// Lists the awake clumps (all of them when nothing sleeps; with `owned`, of those only: a
  /// rank's own, over MPI ranks) and sizes the per-thread lists.
  void list_awake(bool sleeping, const std::vector<char>* owned = nullptr);
};

}  // namespace uwb::dem
