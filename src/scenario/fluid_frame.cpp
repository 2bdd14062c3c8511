#include "fluid_frame.hpp"

#include <fmt/format.h>

namespace uwb::scenario {

namespace {
// The owned cells' values of a field over the stored cells.
template <class T>
std::vector<T> owned(const fluid::Solver& s, const std::vector<T>& v, int comps) {
  std::vector<T> r;
  r.reserve(s.owned_box().cells() * comps);
  for (std::size_t c = 0; c < s.grid().cells(); ++c)
    if (s.owns(c)) r.insert(r.end(), v.begin() + c * comps, v.begin() + (c + 1) * comps);
  return r;
}
}  // namespace

std::string write_fluid_frame(const fluid::Solver& s, const std::filesystem::path& dir,
                              const std::string& stem, std::vector<vtk::Field> fields) {
  const auto& g = s.global_grid();
  const auto& d = s.decomposition();
  if (d.ranks() == 1) {
    vtk::write_rectilinear(dir / "vtk" / (stem + ".vtr"), g.nodes(0), g.nodes(1), g.nodes(2),
                           fields);
    return "vtk/" + stem + ".vtr";
  }
  for (auto& f : fields)
    if (f.i32.empty())
      f.f32 = owned(s, f.f32, f.components);
    else
      f.i32 = owned(s, f.i32, f.components);
  auto piece = [&](int r) { return fmt::format("{}_{}.vtr", stem, r); };
  const auto& own = s.owned_box();
  std::array<std::vector<double>, 3> nodes;
  for (int a = 0; a < 3; ++a)
    nodes[a].assign(g.nodes(a).begin() + own.lo[a], g.nodes(a).begin() + own.hi[a] + 1);
  const std::array<int, 3> whole{g.nx(), g.ny(), g.nz()};
  vtk::write_rectilinear_piece(dir / "vtk" / piece(s.comm().rank()), nodes[0], nodes[1], nodes[2],
                               own.lo, whole, fields);
  if (s.comm().root()) {
    std::vector<vtk::RectilinearPiece> pieces;
    for (int r = 0; r < d.ranks(); ++r) {
      const auto& b = d.box(r);
      pieces.push_back({piece(r), b.lo, {b.n(0), b.n(1), b.n(2)}});
    }
    vtk::write_parallel_rectilinear(dir / "vtk" / (stem + ".pvtr"), whole, pieces, fields);
  }
  return "vtk/" + stem + ".pvtr";
}

}  // namespace uwb::scenario
