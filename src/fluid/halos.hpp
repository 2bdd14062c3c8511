#pragma once
// The solver's ghost exchanges (private to the fluid library: solver.cpp and distribution.cpp).
#include "uwblast/fluid/solver.hpp"
#include "uwblast/parallel/transfer.hpp"

namespace uwb::fluid {

struct Solver::Halos {
  Halos(const par::Comm& comm, const par::Decomposition& d)
      : cells(comm, d, kGhost),
        faces{par::FaceHalo(comm, d, kGhost, 0), par::FaceHalo(comm, d, kGhost, 1),
              par::FaceHalo(comm, d, kGhost, 2)} {}
  par::Halo cells;
  std::array<par::FaceHalo, 3> faces;
  // The owned cells' part of the pressure system, packed for hypre.
  std::vector<double> coeffs, rhs, x;
};

}  // namespace uwb::fluid
