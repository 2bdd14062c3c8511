#include "uwblast/scenario/blast/plaster.hpp"

#include <algorithm>
#include <array>
#include <cmath>

#include <fmt/format.h>

#include "uwblast/core/error.hpp"

namespace uwb::scenario::blast {

std::vector<PlasterFace> add_plaster_bonds(dem::System& s, const BenchGeometry& g,
                                           const std::vector<Vec3>& initial,
                                           const PlasterSkin& skin, double zeta) {
  std::vector<PlasterFace> faces;
  if (!(skin.thickness > 0)) return faces;
  const double a = g.block_size, k = skin.stiffness(), f_break = skin.break_force(a);
  const int n = g.blocks_per_edge;
  // The lattice index of each block from its initial centre (the stack fills the lattice from
  // its lowest corner; a cut hole leaves gaps).
  Vec3 lo{1e300, 1e300, 1e300};
  for (const Vec3& p : initial)
    lo = {std::min(lo.x, p.x), std::min(lo.y, p.y), std::min(lo.z, p.z)};
  std::vector<int> at(std::size_t(n) * n * n, -1);  // lattice (i, j, k) -> clump
  for (std::size_t c = 0; c < initial.size(); ++c) {
    const Vec3 d = (1 / a) * (initial[c] - lo);
    at[std::lround(d.x) + n * (std::lround(d.y) + n * std::lround(d.z))] = int(c);
  }
  auto clump = [&](int i, int j, int l) {
    const bool inside = i >= 0 && j >= 0 && l >= 0 && i < n && j < n && l < n;
    return inside ? at[i + std::size_t(n) * (j + std::size_t(n) * l)] : -1;
  };
  // The centre of clump c's outer face (outward along `out` in its own frame, which is the
  // world's at the lattice placement).
  auto face_centre = [&](int c, const Vec3& out) {
    return s.position()[c] + rotate(s.orientation()[c], 0.5 * a * out);
  };
  // Damped on the anchor's mass with rotation: on the clumps' masses alone the spin of a block
  // held by six strips (the front's top row) was damped past its explicit step's limit, and a
  // 6 mm skin burst within 0.08 ms of the shot with no load on it.
  auto bond = [&](int c, int other, const Vec3& at_point, PlasterFace face) {
    const double m = s.anchor_mass(c, other, at_point);
    s.add_bond(c, other, at_point, {k, 2 * zeta * std::sqrt(k * m), f_break});
    faces.push_back(face);
  };
  // One face: blocks with index `fixed` = n - 1 on axis `normal`, the other two axes u and v.
  auto skin_face = [&](int normal, PlasterFace face, const std::array<Vec3, 4>& edge_dirs) {
    Vec3 out{};
    out[normal] = 1;
    const int u = (normal + 1) % 3, v = (normal + 2) % 3;
    auto index = [&](int iu, int iv) {
      int ijk[3];
      ijk[normal] = n - 1, ijk[u] = iu, ijk[v] = iv;
      return clump(ijk[0], ijk[1], ijk[2]);
    };
    for (int iv = 0; iv < n; ++iv)
      for (int iu = 0; iu < n; ++iu) {
        const int c = index(iu, iv);
        if (c < 0) continue;
        const Vec3 fc = face_centre(c, out);
        for (int dir = 0; dir < 2; ++dir) {  // the neighbours at +u and +v
          const int o = dir == 0 ? index(iu + 1, iv) : index(iu, iv + 1);
          if (o >= 0) bond(c, o, 0.5 * (fc + face_centre(o, out)), face);
        }
        // Edge blocks to the bench: -u, +u, -v, +v, where edge_dirs says (zero: a free edge).
        const int edge[4] = {iu == 0, iu == n - 1, iv == 0, iv == n - 1};
        for (int e = 0; e < 4; ++e)
          if (edge[e] && norm(edge_dirs[e]) > 0) bond(c, -1, fc + 0.5 * a * edge_dirs[e], face);
      }
  };
  // Front face (x): u = y (the side plates at both ends), v = z (the concrete below; the top
  // edge turns into the top face's skin).
  skin_face(0, PlasterFace::front, {Vec3{0, -1, 0}, Vec3{0, 1, 0}, Vec3{0, 0, -1}, Vec3{}});
  // Top face (z): u = x (the back plate at the low end; the front edge turns into the front
  // face's skin), v = y (the side plates).
  skin_face(2, PlasterFace::top, {Vec3{-1, 0, 0}, Vec3{}, Vec3{0, -1, 0}, Vec3{0, 1, 0}});
  return faces;
}

PlasterSeal::PlasterSeal(const BenchGeometry& g, const dem::BondSet& bonds,
                         const std::vector<PlasterFace>& faces, double eps_min, bool opens_at_break)
    : open_area_(eps_min * g.block_size * g.block_size),
      block_size_(g.block_size),
      at_break_(opens_at_break) {
  const std::vector<Vec3> centres = g.block_centres();  // clump c is the lattice's block c
  const Box C = g.cavity_box();
  const double h = 0.5 * g.block_size;
  std::vector<std::array<int, 2>> patch_of(centres.size(), {-1, -1});  // front, top
  for (std::size_t k = 0; k < bonds.size(); ++k) {
    const int f = faces[k] == PlasterFace::front ? 0 : 1;
    for (const int c : {bonds.a[k], bonds.b[k]}) {
      if (c < 0) continue;  // the bench's end of an edge strip
      int& at = patch_of[std::size_t(c)][f];
      if (at < 0) {
        const Vec3& p = centres[std::size_t(c)];
        fluid::MembranePatch m;
        m.axis = f == 0 ? 0 : 2;
        m.lo = p - Vec3{h, h, h}, m.hi = p + Vec3{h, h, h};
        m.lo[m.axis] = m.hi[m.axis] = f == 0 ? C.hi.x : C.hi.z;  // the cavity's face
        at = int(patches_.size());
        patches_.push_back({m, {}});
      }
      patches_[std::size_t(at)].strips.push_back({k, bonds.b[k] < 0 ? 1.0 : 0.5});
    }
  }
  opened_.assign(patches_.size(), 0);
}

// A crack narrower than the pores behind it is the gas's throat: the face stays closed until
// its cracks' open area reaches the pores' (docs/theory.md, "Plaster skin", Seal).
bool PlasterSeal::opens(const Patch& p, const dem::System& dem) const {
  const dem::BondSet& bonds = dem.bonds();
  double area = 0;
  for (const Strip& s : p.strips) {
    if (!bonds.broken[s.bond]) continue;
    if (at_break_) return true;
    area += s.share * block_size_ * norm(dem.bond_opening(s.bond));
  }
  return area > 0 && area >= open_area_;
}

void PlasterSeal::apply(const dem::System& dem, fluid::Solver& fluid) {
  if (patches_.empty()) return;
  std::vector<char> now(patches_.size());
  for (std::size_t p = 0; p < patches_.size(); ++p) {
    if (!opened_[p] && opens(patches_[p], dem)) opened_[p] = 1;
    now[p] = !opened_[p];
  }
  if (now == sealed_) return;  // sealed_ is empty before the first call
  std::vector<fluid::MembranePatch> closed;
  for (std::size_t p = 0; p < patches_.size(); ++p)
    if (now[p]) closed.push_back(patches_[p].face);
  fluid.set_membrane(closed);
  sealed_ = std::move(now);
}

std::size_t PlasterSeal::sealed() const {
  return std::size_t(std::count(sealed_.begin(), sealed_.end(), char(1)));
}

void PlasterSeal::save(checkpoint::Writer& w) const {
  if (!patches_.empty()) w.put("seal/opened", opened_);
}

void PlasterSeal::load(const checkpoint::Reader& r) {
  if (patches_.empty()) return;
  r.get("seal/opened", opened_);
  if (opened_.size() != patches_.size())
    throw Error(fmt::format("checkpoint: seal/opened has {} faces, the case's skin {}",
                            opened_.size(), patches_.size()));
}

}  // namespace uwb::scenario::blast
