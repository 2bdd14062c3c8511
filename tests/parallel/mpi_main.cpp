// GoogleTest main for the tests that run on several MPI ranks (CTest starts them with mpiexec):
// MPI is initialised first; every rank runs every test, and a failure on any rank fails the run.
#include <gtest/gtest.h>

#include "uwblast/parallel/comm.hpp"

int main(int argc, char** argv) {
  uwb::par::ensure_mpi();
  ::testing::InitGoogleTest(&argc, argv);
  if (uwb::par::Comm::world().rank() != 0) {
    auto& listeners = ::testing::UnitTest::GetInstance()->listeners();
    delete listeners.Release(listeners.default_result_printer());  // one rank prints progress
  }
  return RUN_ALL_TESTS();
}
