#include "uwblast/parallel/transfer.hpp"

#include <fmt/format.h>

#include <cstring>

#include "uwblast/core/error.hpp"

namespace uwb::par {

namespace {
constexpr int kTag = 7101;

// Rows of `box` (x fastest) between a storage array and a packed buffer.
void copy_rows(const IndexBox& box, const IndexBox& storage, std::size_t cell_bytes,
               const char* from, char* to, bool pack) {
  const std::size_t row = std::size_t(box.n(0)) * cell_bytes;
  std::size_t packed = 0;
  for (int k = box.lo[2]; k < box.hi[2]; ++k)
    for (int j = box.lo[1]; j < box.hi[1]; ++j, packed += row) {
      const std::size_t at = storage.offset(box.lo[0], j, k) * cell_bytes;
      if (pack)
        std::memcpy(to + packed, from + at, row);
      else
        std::memcpy(to + at, from + packed, row);
    }
}
}  // namespace

BoxTransfer::BoxTransfer(const Comm& comm, std::vector<IndexBox> sources,
                         std::vector<IndexBox> needs)
    : comm_(comm) {
  const int n = comm.size(), me = comm.rank();
  if (int(sources.size()) != n || int(needs.size()) != n)
    throw Error(fmt::format("transfer: {} source and {} target boxes for {} ranks", sources.size(),
                            needs.size(), n));
  for (int q = 0; q < n; ++q) {
    if (q == me) continue;
    const IndexBox s = sources[me].intersect(needs[q]), r = needs[me].intersect(sources[q]);
    if (!s.empty()) send_.push_back({q, s});
    if (!r.empty()) recv_.push_back({q, r});
  }
  self_ = sources[me].intersect(needs[me]);
}

std::size_t BoxTransfer::cells_sent() const {
  std::size_t c = 0;
  for (auto& p : send_) c += p.cells.cells();
  return c;
}

std::size_t BoxTransfer::cells_received() const {
  std::size_t c = 0;
  for (auto& p : recv_) c += p.cells.cells();
  return c;
}

void BoxTransfer::run_bytes(const void* src_v, const IndexBox& src_storage, void* dst_v,
                            const IndexBox& dst_storage, std::size_t cell_bytes) const {
  const char* src = static_cast<const char*>(src_v);
  char* dst = static_cast<char*>(dst_v);
  std::vector<std::vector<char>> in(recv_.size()), out(send_.size());
  std::vector<MPI_Request> req;
  req.reserve(recv_.size() + send_.size());
  for (std::size_t i = 0; i < recv_.size(); ++i) {
    in[i].resize(recv_[i].cells.cells() * cell_bytes);
    req.emplace_back();
    MPI_Irecv(in[i].data(), int(in[i].size()), MPI_BYTE, recv_[i].peer, kTag, comm_.raw(),
              &req.back());
  }
  for (std::size_t i = 0; i < send_.size(); ++i) {
    out[i].resize(send_[i].cells.cells() * cell_bytes);
    copy_rows(send_[i].cells, src_storage, cell_bytes, src, out[i].data(), true);
    req.emplace_back();
    MPI_Isend(out[i].data(), int(out[i].size()), MPI_BYTE, send_[i].peer, kTag, comm_.raw(),
              &req.back());
  }
  // The rank's own part, unless source and target are one array (a halo: already in place).
  if (!self_.empty() && !(src == dst && src_storage == dst_storage)) {
    std::vector<char> mine(self_.cells() * cell_bytes);
    copy_rows(self_, src_storage, cell_bytes, src, mine.data(), true);
    copy_rows(self_, dst_storage, cell_bytes, mine.data(), dst, false);
  }
  MPI_Waitall(int(req.size()), req.data(), MPI_STATUSES_IGNORE);
  for (std::size_t i = 0; i < recv_.size(); ++i)
    copy_rows(recv_[i].cells, dst_storage, cell_bytes, in[i].data(), dst, false);
}

namespace {
std::vector<IndexBox> grown_boxes(const Decomposition& d, int ghost) {
  std::vector<IndexBox> g;
  for (auto& b : d.boxes()) g.push_back(b.empty() ? b : b.grown(ghost, d.global()));
  return g;
}
// The faces normal to `axis` that each rank owns (its cells' low faces, and the grid's last face
// where its box reaches it) and stores (those of its cells grown by `ghost`, both ends).
std::vector<IndexBox> owned_faces(const Decomposition& d, int axis) {
  std::vector<IndexBox> b = d.boxes();
  for (auto& f : b)
    if (!f.empty() && f.hi[axis] == d.global().hi[axis]) f.hi[axis] += 1;
  return b;
}

std::vector<IndexBox> stored_faces(const Decomposition& d, int ghost, int axis) {
  std::vector<IndexBox> b = grown_boxes(d, ghost);
  for (auto& f : b)
    if (!f.empty()) f.hi[axis] += 1;
  return b;
}
}  // namespace

FaceHalo::FaceHalo(const Comm& comm, const Decomposition& d, int ghost, int axis)
    : stored_(stored_faces(d, ghost, axis)[comm.rank()]),
      transfer_(comm, owned_faces(d, axis), stored_faces(d, ghost, axis)) {}

Regrid::Regrid(const Comm& comm, const Decomposition& from, const Decomposition& to, int ghost)
    : from_(grown_boxes(from, ghost)[comm.rank()]),
      to_(grown_boxes(to, ghost)[comm.rank()]),
      cells_(comm, from.boxes(), grown_boxes(to, ghost)) {
  for (int a = 0; a < 3; ++a) {
    faces_from_[a] = stored_faces(from, ghost, a)[comm.rank()];
    faces_to_[a] = stored_faces(to, ghost, a)[comm.rank()];
    faces_.emplace_back(comm, owned_faces(from, a), stored_faces(to, ghost, a));
  }
}

Halo::Halo(const Comm& comm, const Decomposition& d, int ghost)
    : owned_(d.box(comm.rank())),
      stored_(owned_.empty() ? owned_ : owned_.grown(ghost, d.global())),
      transfer_(comm, d.boxes(), grown_boxes(d, ghost)) {}

}  // namespace uwb::par
