add_executable(uwblast_fluid_tests test_fluid_solver.cpp test_bubble_images.cpp test_case_section.cpp
               test_fluid_checkpoint.cpp test_charge_start.cpp
               test_delayed_charge.cpp test_membrane.cpp)
target_link_libraries(uwblast_fluid_tests PRIVATE uwblast_fluid GTest::gtest_main)
# Under ASan, Open MPI's allocations at MPI_Init are reported as leaks; full stacks let the
# suppression file match them (no effect on the release build).
gtest_discover_tests(uwblast_fluid_tests DISCOVERY_TIMEOUT 60 PROPERTIES ENVIRONMENT
  "LSAN_OPTIONS=suppressions=${CMAKE_CURRENT_SOURCE_DIR}/lsan.supp:print_suppressions=0;ASAN_OPTIONS=fast_unwind_on_malloc=0")
# The pressure solve over 1 to 4 ranks, each passing only its own box to hypre; the whole solver
# distributed against the whole-grid solve.
add_executable(uwblast_fluid_mpi_tests test_pressure_ranks.cpp test_solver_ranks.cpp
               ${PROJECT_SOURCE_DIR}/tests/parallel/mpi_main.cpp)
target_link_libraries(uwblast_fluid_mpi_tests PRIVATE uwblast_fluid GTest::gtest)
add_mpi_tests(fluid.pressure uwblast_fluid_mpi_tests)
# (3 and 4 ranks in the Release run only, as add_mpi_tests says: 1 and 2 ranks run the owned box
# and its ghosts, the halo exchange and hypre on each rank's box sanitized; the Release run still
# compares 3 and 4 ranks with the whole grid cell by cell.)
