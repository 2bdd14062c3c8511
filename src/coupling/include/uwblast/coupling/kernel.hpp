#pragma once
// Fluid fraction from the blocks. Each block's displaced volume is spread over the cells with a
// smooth, compact, separable kernel a few block diameters wide; the kernel is integrated
// exactly over each cell (so the weights are smooth in the block position even when the block
// is as large as a cell), solid cells get no weight, and the weights are renormalised to sum to
// one, so the total solid volume on the grid equals the sum of the block volumes to rounding.
#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include <string>

#include "uwblast/core/grid.hpp"
#include "uwblast/core/registry.hpp"
#include "uwblast/core/vec3.hpp"

namespace uwb::coupling {

struct KernelOptions {
  std::string shape = "raised_cosine";  // a name of fraction_kernels()
  double width = 3.0;                   // full kernel width in block diameters
  double min_cells = 1.0;               // half-width at least this many local cell widths
  double eps_min = 0.4;                 // lower clip of the fluid fraction
};

/// Per-block cell weights in compressed rows: block p owns entries offset[p] .. offset[p+1].
struct Stencils {
  std::vector<std::size_t> offset{0};
  std::vector<std::size_t> cell;
  std::vector<double> weight;
  std::size_t blocks() const { return offset.size() - 1; }
};

/// The shape of the separable kernel on s = (x - x_p)/h, zero outside [-1, 1].
class FractionKernel {
 public:
  virtual ~FractionKernel() = default;
  /// The 1D kernel's integral over [s0, s1] (1 over [-1, 1]): a cell's weight along one axis.
  virtual double integral(double s0, double s1) const = 0;
};
/// raised_cosine (the kernel is C1, its integral C2).
const ModelRegistry<FractionKernel>& fraction_kernels();

/// The kernel's half-width along `axis` for a block of force diameter d at x (m).
double kernel_half_width(const uwb::Grid& g, const KernelOptions& opt, int axis, double x,
                         double diameter);

/// Build the stencils of all blocks (positions, force diameters) with the kernel `shape` (of
/// opt.shape, built once by the caller). `solid` may be empty. With `only` (one flag a block),
/// the others get an empty stencil (a rank's part of the grid: the blocks that reach it).
void build_stencils(const uwb::Grid& g, std::span<const std::uint8_t> solid,
                    std::span<const Vec3> position, std::span<const double> diameter,
                    const FractionKernel& shape, const KernelOptions& opt, Stencils& out,
                    std::span<const std::uint8_t> only = {});

/// per_cell[c] += sum_p value[p] w_pc  (a volume or a force; the sum over cells is exact).
void deposit(const Stencils& s, std::span<const double> value, std::span<double> per_cell);
/// Kernel average of a cell field at block p: sum_c w_pc f_c.
double gather(const Stencils& s, std::size_t p, std::span<const double> per_cell);

/// eps = clip(1 - solid_volume / V_cell, eps_min, 1); solid cells get 1.
void fluid_fraction(const uwb::Grid& g, std::span<const std::uint8_t> solid,
                    std::span<const double> solid_volume, double eps_min, std::span<double> eps);

}  // namespace uwb::coupling
