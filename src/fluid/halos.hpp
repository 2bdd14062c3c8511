#pragma once
// The solver's ghost exchanges (private to the fluid library: solver.cpp and distribution.cpp).
#include "uwblast/fluid/solver.hpp"
#include "uwblast/parallel/transfer.hpp"

namespace uwb::fluid {

struct Solver::Halos {
  Halos(const par::Comm& comm, const par::Decomposition& d, int ghost)
      : cells(comm, d, ghost),
        faces{par::FaceHalo(comm, d, ghost, 0), par::FaceHalo(comm, d, ghost, 1),
              par::FaceHalo(comm, d, ghost, 2)} {}
  par::Halo cells;
  std::array<par::FaceHalo, 3> faces;
  // The owned cells' part of the pressure system, packed for hypre.
  std::vector<double> coeffs, rhs, x;
};

}  // namespace uwb::fluid
