#include "uwblast/coupling/kernel.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "uwblast/core/error.hpp"
#include "uwblast/core/parallel_for.hpp"

namespace uwb::coupling {

namespace {

class RaisedCosine final : public FractionKernel {
 public:
  double integral(double s0, double s1) const override { return cdf(s1) - cdf(s0); }

 private:
  static double cdf(double s) {
    if (s <= -1) return 0;
    if (s >= 1) return 1;
    return 0.5 * (1 + s + std::sin(M_PI * s) / M_PI);
  }
};

// Cell width along `axis` at coordinate x, interpolated linearly between cell centres so the
// kernel width does not jump where a graded grid changes spacing.
double local_width(const uwb::Grid& g, int axis, double x) {
  const int n = g.n(axis);
  if (n == 1 || x <= g.center(axis, 0)) return g.width(axis, 0);
  if (x >= g.center(axis, n - 1)) return g.width(axis, n - 1);
  int i = g.locate(axis, x);
  if (x < g.center(axis, i)) --i;
  const double t = (x - g.center(axis, i)) / (g.center(axis, i + 1) - g.center(axis, i));
  return (1 - t) * g.width(axis, i) + t * g.width(axis, i + 1);
}

// 1D weights of the cells overlapping [x - h, x + h].
void axis_weights(const uwb::Grid& g, const FractionKernel& shape, int axis, double x, double h,
                  int& first, std::vector<double>& w) {
  first = g.locate(axis, x - h);
  const int last = g.locate(axis, x + h);
  w.clear();
  for (int i = first; i <= last; ++i)
    w.push_back(shape.integral((g.node(axis, i) - x) / h, (g.node(axis, i + 1) - x) / h));
  // Outside the domain the kernel is cut off; the renormalisation below gives it back.
}

}  // namespace

const ModelRegistry<FractionKernel>& fraction_kernels() {
  static const ModelRegistry<FractionKernel> r = [] {
    ModelRegistry<FractionKernel> r("fluid-fraction kernel");
    r.add("raised_cosine", "(1 + cos(pi s))/2 on s in [-1, 1]: C1, its integral C2",
          [] { return std::make_unique<RaisedCosine>(); });
    return r;
  }();
  return r;
}

double kernel_half_width(const uwb::Grid& g, const KernelOptions& opt, int axis, double x,
                         double diameter) {
  return std::max(0.5 * opt.width * diameter, opt.min_cells * local_width(g, axis, x));
}

void build_stencils(const uwb::Grid& g, std::span<const std::uint8_t> solid,
                    std::span<const Vec3> position, std::span<const double> diameter,
                    const FractionKernel& shape, const KernelOptions& opt, Stencils& out,
                    std::span<const std::uint8_t> only) {
  const std::size_t n = position.size();
  out.offset.assign(1, 0);
  out.cell.clear();
  out.weight.clear();
  std::vector<double> w[3];
  for (std::size_t p = 0; p < n; ++p) {
    const Vec3 x = position[p];
    if (!std::isfinite(x.x) || !std::isfinite(x.y) || !std::isfinite(x.z))
      throw Error(fmt::format("coupling: block {} has a non-finite position", p));
    if (!only.empty() && !only[p]) {
      out.offset.push_back(out.cell.size());
      continue;
    }
    int first[3];
    for (int a = 0; a < 3; ++a)
      axis_weights(g, shape, a, x[a], kernel_half_width(g, opt, a, x[a], diameter[p]), first[a],
                   w[a]);
    const std::size_t begin = out.cell.size();
    double sum = 0;
    for (std::size_t k = 0; k < w[2].size(); ++k)
      for (std::size_t j = 0; j < w[1].size(); ++j)
        for (std::size_t i = 0; i < w[0].size(); ++i) {
          const std::size_t c = g.index(first[0] + int(i), first[1] + int(j), first[2] + int(k));
          const double wc = w[0][i] * w[1][j] * w[2][k];
          if (wc <= 0 || (!solid.empty() && solid[c])) continue;
          out.cell.push_back(c);
          out.weight.push_back(wc);
          sum += wc;
        }
    if (sum <= 0) {
      // Entirely inside blocked cells (or outside the grid): keep the volume in the nearest
      // cell rather than losing it; the fluid fraction there is irrelevant anyway.
      out.cell.push_back(g.index(g.locate(0, x.x), g.locate(1, x.y), g.locate(2, x.z)));
      out.weight.push_back(1.0);
      sum = 1.0;
    }
    for (std::size_t e = begin; e < out.weight.size(); ++e) out.weight[e] /= sum;
    out.offset.push_back(out.cell.size());
  }
}

void deposit(const Stencils& s, std::span<const double> value, std::span<double> per_cell) {
  // Serial over blocks in a fixed order: deterministic sums.
  for (std::size_t p = 0; p < s.blocks(); ++p)
    for (std::size_t e = s.offset[p]; e < s.offset[p + 1]; ++e)
      per_cell[s.cell[e]] += value[p] * s.weight[e];
}

double gather(const Stencils& s, std::size_t p, std::span<const double> per_cell) {
  double r = 0;
  for (std::size_t e = s.offset[p]; e < s.offset[p + 1]; ++e)
    r += s.weight[e] * per_cell[s.cell[e]];
  return r;
}

void fluid_fraction(const uwb::Grid& g, std::span<const std::uint8_t> solid,
                    std::span<const double> solid_volume, double eps_min, std::span<double> eps) {
  parallel_for(g.nx(), g.ny(), g.nz(), [&](int i, int j, int k) {
    const std::size_t c = g.index(i, j, k);
    eps[c] = (!solid.empty() && solid[c])
                 ? 1.0
                 : std::clamp(1.0 - solid_volume[c] / g.volume(i, j, k), eps_min, 1.0);
  });
}

}  // namespace uwb::coupling
