#pragma once
// Cell loops over a 3-D index box, threaded with OpenMP (in the spirit of AMReX's ParallelFor).
// The k planes are split statically between the threads, so each (i, j, k) is visited exactly
// once by one thread; a body that writes only its own cell (or face) gives the same result for
// any thread count. Sums of doubles go through ExactSum (order-free), maxima through
// parallel_max, which is exact (a maximum does not depend on the order), so it equals the serial
// loop. parallel_for_lines is for bodies that scatter along one axis (a face adding to the cells on
// either side): each line along that axis is one thread's, visited in increasing order.
//
//   parallel_for(nx, ny, nz, [&](int i, int j, int k) { out[g.index(i, j, k)] = ...; });
#include <algorithm>
#include <cstddef>
#include <vector>

namespace uwb {

/// Below this many cells a loop runs on one thread (the thread start costs more than it saves).
inline constexpr long long kParallelForMinCells = 4096;

template <class F>
void parallel_for(int nx, int ny, int nz, F&& f) {
  const bool par = (long long)nx * ny * nz >= kParallelForMinCells;
#pragma omp parallel for schedule(static) if (par)
  for (int k = 0; k < nz; ++k)
    for (int j = 0; j < ny; ++j)
      for (int i = 0; i < nx; ++i) f(i, j, k);
}

/// The largest of init and f(i, j, k) over the box, by std::max as a serial loop `m =
/// std::max(m, f(i, j, k))` from m = init: NaN values are passed over, and the result equals the
/// serial loop's for any thread count (up to the sign of a zero, when +0 and -0 tie).
template <class F>
double parallel_max(int nx, int ny, int nz, double init, F&& f) {
  std::vector<double> plane(nz > 0 ? nz : 0, init);
  const bool par = (long long)nx * ny * nz >= kParallelForMinCells;
#pragma omp parallel for schedule(static) if (par)
  for (int k = 0; k < nz; ++k) {
    double m = init;
    for (int j = 0; j < ny; ++j)
      for (int i = 0; i < nx; ++i) m = std::max(m, f(i, j, k));
    plane[k] = m;
  }
  double total = init;
  for (double m : plane) total = std::max(total, m);
  return total;
}

/// A loop over [0, n) for flat arrays (one element per index), split statically.
template <class F>
void parallel_for_range(std::size_t n, F&& f) {
  const bool par = (long long)n >= kParallelForMinCells;
#pragma omp parallel for schedule(static) if (par)
  for (std::size_t c = 0; c < n; ++c) f(c);
}

/// A loop over the rows (j, k) of an nx x ny x nz box, the k planes split between the threads:
/// f(j, k) runs the row's own loop over i (e.g. with a running face index), in order.
template <class F>
void parallel_for_rows(int nx, int ny, int nz, F&& f) {
  const bool par = (long long)nx * ny * nz >= kParallelForMinCells;
#pragma omp parallel for schedule(static) if (par)
  for (int k = 0; k < nz; ++k)
    for (int j = 0; j < ny; ++j) f(j, k);
}

/// parallel_for_rows for a row body that may also write the neighbours -+ 1 along axis D (e.g.
/// a D-face adding to the cells on either side): each line along D is one thread's and is
/// visited in increasing order along D, so every element receives its contributions in the
/// order of the serial (k, j, i) loop, for any thread count.
template <int D, class F>
void parallel_for_lines(int nx, int ny, int nz, F&& f) {
  static_assert(D >= 0 && D < 3);
  if constexpr (D < 2) {
    parallel_for_rows(nx, ny, nz, f);  // a k plane holds whole lines along x and y
  } else {
    const bool par = (long long)nx * ny * nz >= kParallelForMinCells;
#pragma omp parallel for schedule(static) if (par)
    for (int j = 0; j < ny; ++j)
      for (int k = 0; k < nz; ++k) f(j, k);
  }
}

}  // namespace uwb
