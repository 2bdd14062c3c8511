// The coupler on a rank's part of a distributed fluid grid: which blocks it handles (their kernel
// reaches an owned cell) and owns (their centre lies in one), and the check that a handled
// block's stencil and its flow sample lie inside the part.
#include <fmt/format.h>

#include "uwblast/core/error.hpp"
#include "uwblast/coupling/coupler.hpp"

namespace uwb::coupling {

void Coupler::set_part(GridPart part) {
  if (has_fraction_) throw Error("coupling: the grid part is set before the first exchange");
  install_part(std::move(part));
}

void Coupler::install_part(GridPart part) {
  for (int a = 0; a < 3; ++a)
    if (!(0 <= part.own_lo[a] && part.own_lo[a] < part.own_hi[a] && part.own_hi[a] <= grid_->n(a)))
      throw Error(fmt::format("coupling: owned cells [{}, {}) along axis {} of a part of {} cells",
                              part.own_lo[a], part.own_hi[a], a, grid_->n(a)));
  part_ = std::make_unique<GridPart>(std::move(part));
}

bool Coupler::owns_cell(int i, int j, int k) const {
  if (!part_) return true;
  const int ijk[3] = {i, j, k};
  for (int a = 0; a < 3; ++a)
    if (ijk[a] < part_->own_lo[a] || ijk[a] >= part_->own_hi[a]) return false;
  return true;
}

void Coupler::classify_blocks(const ParticleView& p) {
  const uwb::Grid& g = *grid_;
  const GridPart& part = *part_;
  const std::size_t n = p.size();
  handled_.assign(n, 0), owned_.assign(n, 0);
  for (std::size_t b = 0; b < n; ++b) {
    const Vec3 x = p.position[b];
    bool reach = true, own = true;
    double h[3];
    for (int a = 0; a < 3; ++a) {
      const double lo = g.node(a, part.own_lo[a]), hi = g.node(a, part.own_hi[a]);
      h[a] = kernel_half_width(g, opt_.kernel, a, x[a], p.diameter[b]);
      reach = reach && x[a] + h[a] > lo && x[a] - h[a] < hi;
      const bool top = part.at_hi[a] && part.own_hi[a] == g.n(a);  // the domain's last cell
      own = own && x[a] >= lo && (x[a] < hi || (top && x[a] <= hi));
    }
    handled_[b] = reach, owned_[b] = own;
    if (!reach) continue;
    // The stencil (x +- h) and the flow sample (the two cells about x, and their neighbours
    // for the gradients) must be the part's own or ghost cells, except where the part ends at the
    // domain's boundary (there the whole grid's kernel is cut off as well).
    for (int a = 0; a < 3; ++a) {
      const int c = g.locate(a, x[a]);
      const int i0 = x[a] < g.center(a, c) ? c - 1 : c;
      const bool out_lo = !part.at_lo[a] && (x[a] - h[a] <= g.node(a, 0) || i0 - 1 < 0);
      const bool out_hi = !part.at_hi[a] && (x[a] + h[a] >= g.node(a, g.n(a)) || i0 + 2 >= g.n(a));
      if (out_lo || out_hi)
        throw Error(fmt::format(
            "coupling: block {} at ({:.4g}, {:.4g}, {:.4g}) m (kernel half-width {:.3g} m) "
            "reaches past this rank's ghost cells along axis {}: the fluid needs more ghost "
            "layers",
            b, x.x, x.y, x.z, h[a], a));
    }
  }
}

}  // namespace uwb::coupling
