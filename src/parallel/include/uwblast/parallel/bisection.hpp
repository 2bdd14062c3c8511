#pragma once
// Recursive coordinate bisection of weighted points into boxes: the DEM's regions over the ranks,
// cut where the blocks' work splits in proportion to the parts on each side. Every rank holds
// every block, so the cut runs serially on each (no messages) and every rank gets the same boxes;
// the fluid's grid, whose cells no rank holds whole, goes through Zoltan (decomposition.hpp).
#include <vector>

#include "uwblast/core/box.hpp"

namespace uwb::par {

/// `parts` boxes that tile space (the outermost faces at +-infinity): each cut across the longest
/// extent of its points, at the weighted split in proportion to the parts on its two sides,
/// midway between the two points it falls between. Ties keep the points' order, so the same
/// points and weights give the same boxes. Weights must be >= 0; points may be fewer than parts
/// (a box without points is cut at its points' middle).
std::vector<Box> bisect_points(const std::vector<Vec3>& x, const std::vector<double>& weight,
                               int parts);

}  // namespace uwb::par
