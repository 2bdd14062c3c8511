#pragma once
// Moving cell data between ranks' boxes of one global grid. Each rank holds an array over a
// storage box (x fastest, `ncomp` values per cell). A transfer copies, for every pair of ranks
// (p, q), the cells that p is the source of and q needs: a halo exchange is the transfer from
// the owned boxes to the owned boxes grown by the ghost layers; a rebalance, from the old owned
// boxes to the new ones.
#include <array>
#include <cstddef>
#include <vector>

#include "uwblast/parallel/comm.hpp"
#include "uwblast/parallel/decomposition.hpp"
#include "uwblast/parallel/index_box.hpp"

namespace uwb::par {

class BoxTransfer {
 public:
  /// sources[r]: the cells rank r holds authoritatively; needs[r]: the cells it must hold after.
  BoxTransfer(const Comm& comm, std::vector<IndexBox> sources, std::vector<IndexBox> needs);

  /// Copies between ranks (and, unless src and dst are one array, within this one). `src` is
  /// over `src_storage`, which contains sources[rank]; `dst` over `dst_storage`, which contains
  /// needs[rank]. Collective.
  template <class T>
  void run(const std::vector<T>& src, const IndexBox& src_storage, std::vector<T>& dst,
           const IndexBox& dst_storage, int ncomp = 1) const {
    run_bytes(src.data(), src_storage, dst.data(), dst_storage, sizeof(T) * ncomp);
  }
  /// Cells this rank sends to / receives from others, per exchange (the halo's size).
  std::size_t cells_sent() const;
  std::size_t cells_received() const;

 private:
  void run_bytes(const void* src, const IndexBox& src_storage, void* dst,
                 const IndexBox& dst_storage, std::size_t cell_bytes) const;
  Comm comm_;
  struct Piece {
    int peer;
    IndexBox cells;
  };
  std::vector<Piece> send_, recv_;
  IndexBox self_;  // what this rank copies from its own source to its own need
};

/// The ghost layers of a decomposition: each rank stores its box grown by `ghost` cells
/// (clipped to the grid) and exchange() fills the ghosts from their owners.
class Halo {
 public:
  Halo(const Comm& comm, const Decomposition& d, int ghost);
  const IndexBox& owned() const { return owned_; }
  const IndexBox& stored() const { return stored_; }
  template <class T>
  void exchange(std::vector<T>& a, int ncomp = 1) const {
    transfer_.run(a, stored_, a, stored_, ncomp);
  }
  const BoxTransfer& transfer() const { return transfer_; }

 private:
  IndexBox owned_, stored_;
  BoxTransfer transfer_;
};

/// The ghost faces of a MAC grid's faces normal to `axis` (face i along the axis is the low face
/// of cell i; the grid's last face, the high face of its last cell). Each rank owns the low faces
/// of its cells, and the grid's last face where its box reaches it; it stores the faces of its
/// cells grown by `ghost` (clipped to the grid). Indices are face indices: a box of faces spans
/// one more along the axis than its cells.
class FaceHalo {
 public:
  FaceHalo(const Comm& comm, const Decomposition& d, int ghost, int axis);
  const IndexBox& stored() const { return stored_; }
  template <class T>
  void exchange(std::vector<T>& a, int ncomp = 1) const {
    transfer_.run(a, stored_, a, stored_, ncomp);
  }

 private:
  IndexBox stored_;
  BoxTransfer transfer_;
};

/// The moves of a re-partition for arrays stored as a Halo / FaceHalo stores them (each rank's
/// box grown by `ghost`): the cells (or the faces normal to an axis) of this rank's stored part
/// in `from` become those of its stored part in `to`, the ghosts included, each from its owner in
/// `from`. Collective.
class Regrid {
 public:
  Regrid(const Comm& comm, const Decomposition& from, const Decomposition& to, int ghost);
  template <class T>
  std::vector<T> cells(const std::vector<T>& a, int ncomp = 1) const {
    std::vector<T> b(to_.cells() * ncomp);
    cells_.run(a, from_, b, to_, ncomp);
    return b;
  }
  template <class T>
  std::vector<T> faces(int axis, const std::vector<T>& a) const {
    std::vector<T> b(faces_to_[axis].cells());
    faces_[axis].run(a, faces_from_[axis], b, faces_to_[axis]);
    return b;
  }

 private:
  IndexBox from_, to_;
  BoxTransfer cells_;
  std::array<IndexBox, 3> faces_from_, faces_to_;
  std::vector<BoxTransfer> faces_;
};

/// Moves a field from one decomposition to another (after a re-partition): `a` over this rank's
/// box in `from` becomes the field over its box in `to`. Collective.
template <class T>
std::vector<T> redistribute(const Comm& comm, const Decomposition& from, const Decomposition& to,
                            const std::vector<T>& a, int ncomp = 1) {
  BoxTransfer t(comm, from.boxes(), to.boxes());
  std::vector<T> b(to.box(comm.rank()).cells() * ncomp);
  t.run(a, from.box(comm.rank()), b, to.box(comm.rank()), ncomp);
  return b;
}

}  // namespace uwb::par
