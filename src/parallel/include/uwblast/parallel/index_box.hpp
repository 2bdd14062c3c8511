#pragma once
// A box of grid cells in global indices: lo inclusive, hi exclusive, per axis. The unit of the
// decomposition: each rank owns one box of the grid and stores it grown by its ghost layers.
#include <algorithm>
#include <array>
#include <cstddef>
#include <string>

namespace uwb::par {

struct IndexBox {
  std::array<int, 3> lo{0, 0, 0}, hi{0, 0, 0};

  static IndexBox of_size(int nx, int ny, int nz) { return {{0, 0, 0}, {nx, ny, nz}}; }
  int n(int axis) const { return std::max(0, hi[axis] - lo[axis]); }
  bool empty() const { return n(0) == 0 || n(1) == 0 || n(2) == 0; }
  std::size_t cells() const { return std::size_t(n(0)) * n(1) * n(2); }
  bool contains(int i, int j, int k) const {
    return i >= lo[0] && i < hi[0] && j >= lo[1] && j < hi[1] && k >= lo[2] && k < hi[2];
  }
  /// Offset of global cell (i, j, k) in an array over this box, x fastest.
  std::size_t offset(int i, int j, int k) const {
    return std::size_t(i - lo[0]) +
           std::size_t(n(0)) * (std::size_t(j - lo[1]) + std::size_t(n(1)) * (k - lo[2]));
  }
  IndexBox intersect(const IndexBox& o) const {
    IndexBox r;
    for (int d = 0; d < 3; ++d)
      r.lo[d] = std::max(lo[d], o.lo[d]), r.hi[d] = std::max(r.lo[d], std::min(hi[d], o.hi[d]));
    return r;
  }
  /// This box grown by g cells on every side, then clipped to `bounds`.
  IndexBox grown(int g, const IndexBox& bounds) const {
    IndexBox r;
    for (int d = 0; d < 3; ++d) r.lo[d] = lo[d] - g, r.hi[d] = hi[d] + g;
    return r.intersect(bounds);
  }
  bool operator==(const IndexBox& o) const { return lo == o.lo && hi == o.hi; }
  bool operator!=(const IndexBox& o) const { return !(*this == o); }
  std::string str() const;  // "[lo, hi) x ..." for messages
};

}  // namespace uwb::par
