#include "uwblast/scenario/field/rock_mass.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <tuple>

#include "uwblast/core/error.hpp"

namespace uwb::scenario::field {

double Fragment::sieve_size() const {
  double e[3] = {edges.x, edges.y, edges.z};
  std::sort(e, e + 3);
  return e[1];
}

namespace {
Fragment fragment_of(const Box& b) {
  return {0.5 * (b.lo + b.hi), b.hi - b.lo};
}
}  // namespace

// A fragment stands for the sizes from its parent's band edge M down to m = sqrt(s s'), s its
// sieve size and s' its parts' (volume-weighted): it is left whole with probability
// q = 1 - G(m) / G(M), G the truncated curve, else cut, its parts standing for sizes below m.
// The volume left whole in each band is then G's share of it, G(M) - G(m).
std::vector<Fragment> split_rock_mass(const Box& zone, const RosinRammler& rr, double x_min,
                                      double x_max, std::uint64_t seed) {
  if (!(x_min > 0 && x_max > x_min))
    throw Error(fmt::format("rock mass: needs 0 < x_min < x_max (got {} and {} m)", x_min, x_max));
  for (int d = 0; d < 3; ++d)
    if (!(zone.hi[d] - zone.lo[d] >= x_min))
      throw Error(fmt::format("rock mass: the broken zone is thinner than x_min = {} m", x_min));
  const double p_lo = rr.passing(x_min), p_hi = rr.passing(x_max);
  auto G = [&](double x) { return std::clamp((rr.passing(x) - p_lo) / (p_hi - p_lo), 0.0, 1.0); };
  SplitMix64 rng(seed);
  struct Piece {
    Box box;
    double band_top;  // M
  };
  std::vector<Piece> todo{{zone, 2 * x_max}};
  std::vector<Fragment> out;
  while (!todo.empty()) {  // depth first: the stream of draws fixes the partition
    const Box p = todo.back().box;
    const double band_top = todo.back().band_top;
    todo.pop_back();
    const Vec3 e = p.hi - p.lo;
    const int axis = e.x >= e.y && e.x >= e.z ? 0 : (e.y >= e.z ? 1 : 2);
    const double len = e[axis];
    // The cut leaves both parts at least x_min thick along the axis.
    const double lo = std::max(0.3, x_min / len), hi = std::min(0.7, 1 - x_min / len);
    const double at = p.lo[axis] + len * (lo + (hi - lo) * rng.uniform());
    Box a = p, b = p;
    a.hi[axis] = at, b.lo[axis] = at;
    const Fragment whole = fragment_of(p), fa = fragment_of(a), fb = fragment_of(b);
    const double s = whole.sieve_size(),
                 s_parts = (fa.volume() * fa.sieve_size() + fb.volume() * fb.sieve_size()) /
                           whole.volume();
    const double band_bottom = std::sqrt(s * s_parts);
    const double keep =
        len < 2 * x_min || G(band_top) <= 0 ? 1.0 : 1 - G(band_bottom) / G(band_top);
    if (rng.uniform() < keep) {
      out.push_back(whole);
      continue;
    }
    todo.push_back({b, band_bottom}), todo.push_back({a, band_bottom});
  }
  std::sort(out.begin(), out.end(), [](const Fragment& a, const Fragment& b) {
    return std::tie(a.centre.z, a.centre.y, a.centre.x) <
           std::tie(b.centre.z, b.centre.y, b.centre.x);
  });
  return out;
}

double size_passing_by_volume(std::vector<Fragment> f, double fraction) {
  if (f.empty()) return 0;
  std::sort(f.begin(), f.end(),
            [](const Fragment& a, const Fragment& b) { return a.sieve_size() < b.sieve_size(); });
  double total = 0;
  for (auto& x : f) total += x.volume();
  double below = 0;
  for (std::size_t i = 0; i < f.size(); ++i) {
    const double next = below + f[i].volume();
    if (next >= fraction * total) {
      if (i == 0) return f[0].sieve_size();
      const double s = (fraction * total - below) / f[i].volume();
      return f[i - 1].sieve_size() + s * (f[i].sieve_size() - f[i - 1].sieve_size());
    }
    below = next;
  }
  return f.back().sieve_size();
}

}  // namespace uwb::scenario::field
