// Sleeping clumps: the flags, the awake list.
#include "uwblast/dem/sleep_state.hpp"

#include <omp.h>

namespace uwb::dem {

void SleepState::add(double rim_radius) {
  asleep.push_back(0);
  wake.push_back(0);
  quiet.push_back(0);
  motion.push_back(0);
  f_sleep.push_back({});
  t_sleep.push_back({});
  rim.push_back(rim_radius);
}

void SleepState::wake_clump(int c) {
  asleep.at(c) = 0;
  wake[c] = 0;
  quiet[c] = 0;
}

void SleepState::wake_all() {
  for (std::size_t c = 0; c < asleep.size(); ++c) wake_clump(static_cast<int>(c));
}

std::size_t SleepState::num_asleep() const {
  std::size_t n = 0;
  for (char a : asleep) n += a != 0;
  return n;
}

void SleepState::list_awake(bool sleeping, const std::vector<char>* owned) {
  const std::size_t n = asleep.size();
  const auto threads = static_cast<std::size_t>(omp_get_max_threads());
  if (wake_lists.size() < threads) wake_lists.resize(threads);
  if (!owned && !sleeping && awake.size() == n) return;
  awake.clear();
  std::size_t mine = 0;
  for (std::size_t c = 0; c < n; ++c) {
    if (owned && !(*owned)[c]) continue;
    ++mine;
    if (!asleep[c]) awake.push_back(static_cast<int>(c));
  }
  n_asleep = mine - awake.size();
}

}  // namespace uwb::dem
