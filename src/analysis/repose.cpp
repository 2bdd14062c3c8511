#include "uwblast/analysis/repose.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>

#include "uwblast/core/error.hpp"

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

std::vector<Vec3> read_centres_csv(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw Error(fmt::format("{}: cannot open", path));
  auto split = [](const std::string& line) {
    std::vector<std::string> f;
    std::stringstream ss(line);
    for (std::string x; std::getline(ss, x, ',');) f.push_back(x);
    return f;
  };
  std::string line;
  if (!std::getline(in, line))
    throw Error(fmt::format("{}:1: empty file (want a header x,y,z)", path));
  const auto head = split(line);
  int col[3] = {-1, -1, -1};
  for (int k = 0; k < int(head.size()); ++k)
    for (int d = 0; d < 3; ++d)
      if (head[k] == std::string(1, char('x' + d))) col[d] = k;
  if (col[0] < 0 || col[1] < 0 || col[2] < 0)
    throw Error(fmt::format("{}:1: header '{}' lacks a column x, y or z", path, line));
  std::vector<Vec3> c;
  for (int ln = 2; std::getline(in, line); ++ln) {
    if (line.empty()) continue;
    const auto f = split(line);
    Vec3 p;
    for (int d = 0; d < 3; ++d) {
      std::size_t used = 0;
      try {
        if (col[d] >= int(f.size())) throw std::invalid_argument("missing");
        p[d] = std::stod(f[col[d]], &used);
      } catch (const std::exception&) {
        used = 0;
      }
      if (used == 0)
        throw Error(
            fmt::format("{}:{}: column {} is not a number: '{}'", path, ln, char('x' + d), line));
    }
    c.push_back(p);
  }
  if (c.empty()) throw Error(fmt::format("{}: no rows", path));
  return c;
}

nlohmann::json to_json(const ReposeResult& r) {
  nlohmann::json j;
  j["repose_angle_deg"] = r.angle_deg;
  j["repose_angle_spread_deg"] = r.spread_deg;
  j["repose_sector_angles_deg"] = r.sector_angle_deg;
  j["repose_sectors_used"] = r.sectors_used;
  j["heap_height_mm"] = r.peak_height * 1e3;
  return j;
}

}  // namespace uwb::analysis
