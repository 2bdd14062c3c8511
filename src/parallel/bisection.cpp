#include "uwblast/parallel/bisection.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>

#include "uwblast/core/error.hpp"

namespace uwb::par {
namespace {

struct Cut {
  const std::vector<Vec3>& x;
  const std::vector<double>& w;
  std::vector<Box> boxes;

  // Cuts `box` (holding the points of `ids`) into `parts` boxes, numbered from `first`.
  void split(std::vector<int> ids, const Box& box, int parts, int first) {
    if (parts == 1) {
      boxes[first] = box;
      return;
    }
    constexpr double inf = std::numeric_limits<double>::infinity();
    Vec3 lo{inf, inf, inf}, hi{-inf, -inf, -inf};
    for (int i : ids)
      for (int d = 0; d < 3; ++d)
        lo[d] = std::min(lo[d], x[i][d]), hi[d] = std::max(hi[d], x[i][d]);
    int axis = 0;
    for (int d = 1; d < 3; ++d)
      if (ids.size() > 1 && hi[d] - lo[d] > hi[axis] - lo[axis]) axis = d;
    std::stable_sort(ids.begin(), ids.end(), [&](int a, int b) { return x[a][axis] < x[b][axis]; });
    const int left_parts = parts / 2;
    double total = 0;
    for (int i : ids) total += w[i];
    const double target = total * left_parts / parts;
    // The split k (points [0, k) to the left) whose left weight is nearest the target.
    std::size_t k = 0;
    double left = 0;
    while (k < ids.size() && std::abs(left + w[ids[k]] - target) <= std::abs(left - target))
      left += w[ids[k++]];
    if (ids.size() >= 2) k = std::clamp<std::size_t>(k, 1, ids.size() - 1);
    double at;
    if (ids.size() < 2) {  // nothing to balance: any plane inside the box
      const double l = box.lo[axis], h = box.hi[axis], ref = ids.empty() ? 0.0 : x[ids[0]][axis];
      at = std::isfinite(l) && std::isfinite(h) ? 0.5 * (l + h)
           : std::isfinite(l)                   ? std::max(l, ref) + 1
           : std::isfinite(h)                   ? std::min(h, ref) - 1
                                                : ref;
    } else {
      at = 0.5 * (x[ids[k - 1]][axis] + x[ids[k]][axis]);
      // A point on the plane belongs above it ([lo, hi) ownership): with tied coordinates the
      // cut moves just below them.
      if (x[ids[k]][axis] <= at) at = std::nextafter(x[ids[k]][axis], -inf);
    }
    Box a = box, b = box;
    a.hi[axis] = at, b.lo[axis] = at;
    std::vector<int> lower, upper;
    for (int i : ids) (x[i][axis] < at ? lower : upper).push_back(i);
    split(std::move(lower), a, left_parts, first);
    split(std::move(upper), b, parts - left_parts, first + left_parts);
  }
};

}  // namespace

std::vector<Box> bisect_points(const std::vector<Vec3>& x, const std::vector<double>& weight,
                               int parts) {
  if (parts < 1) throw Error(fmt::format("bisect_points: {} parts (at least 1)", parts));
  if (weight.size() != x.size())
    throw Error(fmt::format("bisect_points: {} weights for {} points", weight.size(), x.size()));
  for (double v : weight)
    if (!(v >= 0) || !std::isfinite(v))
      throw Error(fmt::format("bisect_points: a weight of {} (weights are finite, >= 0)", v));
  constexpr double inf = std::numeric_limits<double>::infinity();
  Cut c{x, weight, std::vector<Box>(parts)};
  std::vector<int> ids(x.size());
  std::iota(ids.begin(), ids.end(), 0);
  c.split(std::move(ids), Box{{-inf, -inf, -inf}, {inf, inf, inf}}, parts, 0);
  return c.boxes;
}

}  // namespace uwb::par
