#include "uwblast/analysis/repose.hpp"

#include <algorithm>
#include <cmath>

namespace uwb::analysis {

ReposeResult repose_angle(const std::vector<Vec3>& c, const ReposeOptions& o) {
  ReposeResult r;
  double rmax = 0;
  for (auto& p : c) rmax = std::max(rmax, std::hypot(p.x - o.axis_x, p.y - o.axis_y));
  const int nbins = int(rmax / o.bin_width) + 1;
  r.surface.assign(o.sectors, std::vector<double>(nbins, 0.0));
  // Radius of the block that sets each bin's height: the fit uses it, not the bin centre,
  // so the bins' width does not bias the slope.
  std::vector<std::vector<double>> at(o.sectors, std::vector<double>(nbins, 0.0));
  for (auto& p : c) {
    const double dx = p.x - o.axis_x, dy = p.y - o.axis_y;
    const double rad = std::hypot(dx, dy);
    double phi = std::atan2(dy, dx);
    if (phi < 0) phi += 2 * M_PI;
    const int s = std::min(o.sectors - 1, int(phi / (2 * M_PI) * o.sectors));
    const int b = std::min(nbins - 1, int(rad / o.bin_width));
    const double h = p.z + o.top_offset - o.floor_z;
    if (h > r.surface[s][b]) r.surface[s][b] = h, at[s][b] = rad;
  }
  for (auto& s : r.surface)
    for (double h : s) r.peak_height = std::max(r.peak_height, h);
  double sum = 0, sum2 = 0;
  for (int s = 0; s < o.sectors; ++s) {
    // Flank of this sector: bins from its highest point outwards, within the height window.
    const auto& h = r.surface[s];
    const int top = int(std::max_element(h.begin(), h.end()) - h.begin());
    std::vector<double> xs, ys;
    for (int b = top; b < nbins; ++b) {
      if (h[b] <= 0) continue;
      if (h[b] >= o.lo_frac * r.peak_height && h[b] <= o.hi_frac * r.peak_height)
        xs.push_back(at[s][b]), ys.push_back(h[b]);
    }
    double ang = NAN;
    if (xs.size() >= 3) {
      double mx = 0, my = 0;
      for (std::size_t i = 0; i < xs.size(); ++i) mx += xs[i], my += ys[i];
      mx /= xs.size(), my /= xs.size();
      double sxy = 0, sxx = 0;
      for (std::size_t i = 0; i < xs.size(); ++i)
        sxy += (xs[i] - mx) * (ys[i] - my), sxx += (xs[i] - mx) * (xs[i] - mx);
      ang = std::atan(-sxy / sxx) * 180 / M_PI;
      sum += ang, sum2 += ang * ang, ++r.sectors_used;
    }
    r.sector_angle_deg.push_back(ang);
  }
  if (r.sectors_used > 0) {
    r.angle_deg = sum / r.sectors_used;
    r.spread_deg = std::sqrt(std::max(0.0, sum2 / r.sectors_used - r.angle_deg * r.angle_deg));
  } else {
    r.angle_deg = NAN;
  }
  return r;
}

}  // namespace uwb::analysis
