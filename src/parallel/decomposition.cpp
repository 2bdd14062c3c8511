// The grid's decomposition by Zoltan's recursive coordinate bisection on tiles of cells.
#include "uwblast/parallel/decomposition.hpp"

#include <fmt/format.h>
#include <zoltan.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "uwblast/core/error.hpp"

namespace uwb::par {

Decomposition Decomposition::on_root(const IndexBox& global, int ranks) {
  std::vector<IndexBox> b(std::max(ranks, 1), IndexBox{global.lo, global.lo});
  b[0] = global;
  return Decomposition(global, std::move(b));
}

Decomposition::Decomposition(IndexBox global, std::vector<IndexBox> boxes)
    : global_(global), boxes_(std::move(boxes)) {}

int Decomposition::owner(int i, int j, int k) const {
  for (int r = 0; r < ranks(); ++r)
    if (boxes_[r].contains(i, j, k)) return r;
  return -1;
}

namespace {

// Tiles: cubes of `edge` cells from the grid's low corner (the last per axis may be shorter).
struct Tiles {
  IndexBox grid;
  int edge = 1;
  std::array<int, 3> n{};
  Tiles(const IndexBox& g, int e) : grid(g), edge(e) {
    for (int d = 0; d < 3; ++d) n[d] = (g.n(d) + e - 1) / e;
  }
  long long count() const { return (long long)n[0] * n[1] * n[2]; }
  unsigned id(int a, int b, int c) const { return unsigned(a + n[0] * (b + n[1] * c)); }
  std::array<int, 3> at(unsigned id) const {
    return {int(id % n[0]), int(id / n[0] % n[1]), int(id / (unsigned(n[0]) * n[1]))};
  }
  IndexBox cells(int a, int b, int c) const {
    const std::array<int, 3> t{a, b, c};
    IndexBox r;
    for (int d = 0; d < 3; ++d)
      r.lo[d] = grid.lo[d] + t[d] * edge, r.hi[d] = std::min(grid.hi[d], r.lo[d] + edge);
    return r;
  }
};

// The tiles of this rank's box with their work, for Zoltan's callbacks.
struct LocalTiles {
  std::vector<unsigned> ids;
  std::vector<float> work;     // `criteria` per tile
  std::vector<double> centre;  // 3 per tile, in cell units
  int dims = 3;                // the coordinates RCB cuts along (2: x and y, columns)
  int criteria = 1;            // weights per tile
};

LocalTiles local_tiles(const Tiles& t, const IndexBox& own, const std::vector<double>& work,
                       int criteria) {
  LocalTiles l;
  l.criteria = criteria;
  if (own.empty()) return l;
  if (!work.empty() && work.size() != own.cells() * criteria)
    throw Error(fmt::format("partition: {} cell weights for a box of {} cells and {} criteria",
                            work.size(), own.cells(), criteria));
  std::array<int, 3> lo{}, hi{};
  for (int d = 0; d < 3; ++d) {
    if ((own.lo[d] - t.grid.lo[d]) % t.edge != 0 ||
        (own.hi[d] != t.grid.hi[d] && (own.hi[d] - t.grid.lo[d]) % t.edge != 0))
      throw Error(
          fmt::format("partition: the box {} is not made of tiles of {} cells", own.str(), t.edge));
    lo[d] = (own.lo[d] - t.grid.lo[d]) / t.edge;
    hi[d] = (own.hi[d] - t.grid.lo[d] + t.edge - 1) / t.edge;
  }
  for (int c = lo[2]; c < hi[2]; ++c)
    for (int b = lo[1]; b < hi[1]; ++b)
      for (int a = lo[0]; a < hi[0]; ++a) {
        const IndexBox cb = t.cells(a, b, c);
        std::vector<double> w(criteria, 0.0);
        for (int k = cb.lo[2]; k < cb.hi[2]; ++k)
          for (int j = cb.lo[1]; j < cb.hi[1]; ++j)
            for (int i = cb.lo[0]; i < cb.hi[0]; ++i)
              for (int q = 0; q < criteria; ++q)
                w[q] += work.empty() ? 1.0 : work[own.offset(i, j, k) * criteria + q];
        l.ids.push_back(t.id(a, b, c));
        for (double v : w) l.work.push_back(float(v));
        for (int d = 0; d < 3; ++d) l.centre.push_back(0.5 * (cb.lo[d] + cb.hi[d]));
      }
  return l;
}

int num_obj(void* data, int* ierr) {
  *ierr = ZOLTAN_OK;
  return int(static_cast<LocalTiles*>(data)->ids.size());
}

void obj_list(void* data, int, int, ZOLTAN_ID_PTR gids, ZOLTAN_ID_PTR lids, int, float* w,
              int* ierr) {
  auto& l = *static_cast<LocalTiles*>(data);
  for (std::size_t i = 0; i < l.ids.size(); ++i) gids[i] = l.ids[i], lids[i] = i;
  std::copy(l.work.begin(), l.work.end(), w);
  *ierr = ZOLTAN_OK;
}

int num_geom(void* data, int* ierr) {
  *ierr = ZOLTAN_OK;
  return static_cast<LocalTiles*>(data)->dims;
}

void geom_multi(void* data, int, int, int n, ZOLTAN_ID_PTR, ZOLTAN_ID_PTR lids, int, double* x,
                int* ierr) {
  auto& l = *static_cast<LocalTiles*>(data);
  for (int i = 0; i < n; ++i)
    for (int d = 0; d < l.dims; ++d) x[l.dims * i + d] = l.centre[3 * lids[i] + d];
  *ierr = ZOLTAN_OK;
}

// Each tile's part on this rank, by Zoltan's RCB (rectilinear cuts: every part is a box).
std::vector<std::pair<unsigned, int>> rcb_parts(const Comm& comm, LocalTiles& l, int nparts) {
  static bool initialised = false;
  if (!initialised) {
    float ver = 0;
    Zoltan_Initialize(0, nullptr, &ver);
    initialised = true;
  }
  Zoltan_Struct* zz = Zoltan_Create(comm.raw());
  const std::string parts = std::to_string(nparts), criteria = std::to_string(l.criteria);
  // Several criteria (phases that wait for each other): each cut minimises the worst one's
  // imbalance (the max norm), trying every direction.
  for (auto [k, v] : {std::pair{"DEBUG_LEVEL", "0"},
                      {"LB_METHOD", "RCB"},
                      {"NUM_GID_ENTRIES", "1"},
                      {"NUM_LID_ENTRIES", "1"},
                      {"OBJ_WEIGHT_DIM", criteria.c_str()},
                      {"RCB_MULTICRITERIA_NORM", "3"},
                      {"RETURN_LISTS", "PARTS"},
                      {"RCB_RECTILINEAR_BLOCKS", "1"},
                      {"AVERAGE_CUTS", "1"},
                      {"IMBALANCE_TOL", "1.02"},
                      {"NUM_GLOBAL_PARTS", parts.c_str()}})
    Zoltan_Set_Param(zz, k, v);
  Zoltan_Set_Num_Obj_Fn(zz, num_obj, &l);
  Zoltan_Set_Obj_List_Fn(zz, obj_list, &l);
  Zoltan_Set_Num_Geom_Fn(zz, num_geom, &l);
  Zoltan_Set_Geom_Multi_Fn(zz, geom_multi, &l);
  int changes = 0, ng = 0, nl = 0, nim = 0, nex = 0;
  ZOLTAN_ID_PTR ig = nullptr, il = nullptr, eg = nullptr, el = nullptr;
  int *ip = nullptr, *ipart = nullptr, *ep = nullptr, *epart = nullptr;
  const int rc = Zoltan_LB_Partition(zz, &changes, &ng, &nl, &nim, &ig, &il, &ip, &ipart, &nex, &eg,
                                     &el, &ep, &epart);
  std::vector<std::pair<unsigned, int>> out;
  if (rc == ZOLTAN_OK)
    for (int i = 0; i < nex; ++i) out.emplace_back(unsigned(eg[i]), epart[i]);
  Zoltan_LB_Free_Part(&ig, &il, &ip, &ipart);
  Zoltan_LB_Free_Part(&eg, &el, &ep, &epart);
  Zoltan_Destroy(&zz);
  if (rc != ZOLTAN_OK) throw Error(fmt::format("partition: Zoltan's RCB failed (code {})", rc));
  return out;
}

}  // namespace

Decomposition partition(const Comm& comm, const Decomposition& current,
                        const std::vector<double>& own_cell_work, PartitionOptions opt) {
  const IndexBox& g = current.global();
  if (current.ranks() != comm.size())
    throw Error(
        fmt::format("partition: a decomposition of {} ranks on {}", current.ranks(), comm.size()));
  const int nr = opt.parts > 0 ? opt.parts : comm.size();
  // Tiles of about 1e5 in all by default: enough freedom for the cuts, little for Zoltan.
  int edge = opt.tile > 0 ? opt.tile : std::max(1, int(std::cbrt(double(g.cells()) / 1e5)));
  const Tiles t(g, edge);
  if (t.count() < nr)
    throw Error(fmt::format(
        "{} ranks cannot share a grid of {} x {} x {} cells cut into {} tiles of {} cells a "
        "side: run with at most {} ranks (or a finer tile)",
        nr, g.n(0), g.n(1), g.n(2), t.count(), edge, t.count()));
  if (opt.criteria < 1) throw Error("partition: at least one criterion");
  LocalTiles l = local_tiles(t, current.box(comm.rank()), own_cell_work, opt.criteria);
  l.dims = opt.columns ? 2 : 3;
  // Every rank learns every tile's part, and builds the same boxes from them.
  std::vector<int> mine;
  for (auto [id, part] : rcb_parts(comm, l, nr)) mine.push_back(int(id)), mine.push_back(part);
  int count = int(mine.size());
  const int np = comm.size();
  std::vector<int> counts(np), displ(np, 0);
  MPI_Allgather(&count, 1, MPI_INT, counts.data(), 1, MPI_INT, comm.raw());
  for (int r = 1; r < np; ++r) displ[r] = displ[r - 1] + counts[r - 1];
  std::vector<int> all(displ[np - 1] + counts[np - 1]);
  MPI_Allgatherv(mine.data(), count, MPI_INT, all.data(), counts.data(), displ.data(), MPI_INT,
                 comm.raw());
  if ((long long)all.size() != 2 * t.count())
    throw Error(fmt::format("partition: {} of {} tiles placed", all.size() / 2, t.count()));
  const int big = std::numeric_limits<int>::max();
  std::vector<std::array<int, 6>> bb(nr, {big, big, big, -1, -1, -1});
  std::vector<long long> tiles_of(nr, 0);
  for (std::size_t i = 0; i < all.size(); i += 2) {
    const int part = all[i + 1];
    const auto a = t.at(unsigned(all[i]));
    for (int d = 0; d < 3; ++d)
      bb[part][d] = std::min(bb[part][d], a[d]), bb[part][3 + d] = std::max(bb[part][3 + d], a[d]);
    ++tiles_of[part];
  }
  std::vector<IndexBox> boxes(nr);
  for (int r = 0; r < nr; ++r) {
    if (tiles_of[r] == 0)
      throw Error(fmt::format(
          "partition: rank {} of {} got no tile of the {} x {} x {} grid (the work is in too few "
          "tiles): run with fewer ranks or a finer tile",
          r, nr, g.n(0), g.n(1), g.n(2)));
    const IndexBox lo = t.cells(bb[r][0], bb[r][1], bb[r][2]);
    const IndexBox hi = t.cells(bb[r][3], bb[r][4], bb[r][5]);
    boxes[r] = {lo.lo, hi.hi};
    long long span = 1;
    for (int d = 0; d < 3; ++d) span *= bb[r][3 + d] - bb[r][d] + 1;
    if (span != tiles_of[r])
      throw Error(fmt::format("partition: rank {}'s tiles do not form a box", r));
  }
  return Decomposition(g, std::move(boxes));
}

double imbalance(const Comm& comm, double own_work) {
  const auto w = comm.gather_all(own_work);
  double sum = 0, mx = 0;
  for (double v : w) sum += v, mx = std::max(mx, v);
  return sum > 0 ? mx / (sum / w.size()) : 1.0;
}

}  // namespace uwb::par
