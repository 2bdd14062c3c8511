// par::bisect_points: the DEM's regions cut by the blocks' work.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "uwblast/parallel/bisection.hpp"

using uwb::Box;
using uwb::Vec3;
using uwb::par::bisect_points;

namespace {

int owner(const std::vector<Box>& boxes, const Vec3& x) {
  int found = -1, n = 0;
  for (std::size_t r = 0; r < boxes.size(); ++r) {
    const Box& b = boxes[r];
    if (x.x >= b.lo.x && x.x < b.hi.x && x.y >= b.lo.y && x.y < b.hi.y && x.z >= b.lo.z &&
        x.z < b.hi.z)
      found = int(r), ++n;
  }
  return n == 1 ? found : -1;  // every point in exactly one box
}

}  // namespace

// A long pile with uneven work (the thrown blocks light, the heap heavy): every part's work is
// within a few of the heaviest point's of the mean, and the boxes tile space.
TEST(Bisection, SplitsTheWorkEvenlyAndTilesSpace) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(0, 1);
  std::vector<Vec3> x;
  std::vector<double> w;
  double wmax = 0, total = 0;
  for (int i = 0; i < 3000; ++i) {
    x.push_back({8 * u(rng) * u(rng), 3 * u(rng), u(rng)});
    w.push_back(x.back().x < 2 ? 1 + 4 * u(rng) : 0.2 * u(rng));
    wmax = std::max(wmax, w.back()), total += w.back();
  }
  for (int parts = 1; parts <= 7; ++parts) {
    const std::vector<Box> boxes = bisect_points(x, w, parts);
    ASSERT_EQ(int(boxes.size()), parts);
    std::vector<double> got(parts, 0.0);
    for (std::size_t i = 0; i < x.size(); ++i) {
      const int r = owner(boxes, x[i]);
      ASSERT_GE(r, 0) << "point " << i << " is in no box or in two (" << parts << " parts)";
      got[r] += w[i];
    }
    // The probes: space far outside the points has an owner too.
    EXPECT_GE(owner(boxes, {-1e9, 1e9, 0}), 0);
    EXPECT_GE(owner(boxes, {1e9, -1e9, 1e9}), 0);
    const int levels = int(std::ceil(std::log2(parts)));
    for (int r = 0; r < parts; ++r)
      EXPECT_NEAR(got[r], total / parts, levels * wmax) << parts << " parts, part " << r;
    EXPECT_EQ(bisect_points(x, w, parts)[parts - 1].lo.x, boxes[parts - 1].lo.x);  // repeatable
  }
}

// Points that share a coordinate, and fewer points than parts: still boxes that tile space.
TEST(Bisection, TiedAndFewPointsStillTile) {
  const std::vector<Vec3> tied(10, Vec3{1, 2, 3});
  const std::vector<double> ones(10, 1.0);
  const auto boxes = bisect_points(tied, ones, 4);
  EXPECT_GE(owner(boxes, tied[0]), 0);
  const std::vector<Vec3> two{{0, 0, 0}, {1, 0, 0}};
  const auto few = bisect_points(two, {1.0, 1.0}, 5);
  for (const Vec3& p : {Vec3{0, 0, 0}, Vec3{1, 0, 0}, Vec3{-5, 3, 2}, Vec3{7, -1, 4}})
    EXPECT_GE(owner(few, p), 0);
  EXPECT_NE(owner(few, two[0]), owner(few, two[1]));
  for (const Box& b : few)
    for (int d = 0; d < 3; ++d) EXPECT_LE(b.lo[d], b.hi[d]);
  EXPECT_THROW(bisect_points(two, {1.0}, 2), std::exception);
  EXPECT_THROW(bisect_points(two, {1.0, -1.0}, 2), std::exception);
}
