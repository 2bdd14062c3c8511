# Unit tests of the DEM library (src/dem) and a reader test of its ParaView output.
add_executable(uwblast_dem_tests test_dem.cpp test_dem_io.cpp test_sleep.cpp test_block_shape.cpp
                                 test_contact_detection.cpp test_dem_checkpoint.cpp
                                 test_blocks.cpp test_bonds.cpp)
target_link_libraries(uwblast_dem_tests PRIVATE uwblast_dem GTest::gtest_main OpenMP::OpenMP_CXX)
gtest_discover_tests(uwblast_dem_tests DISCOVERY_TIMEOUT 60)
# Unity builds (scripts/build.sh, UWBLAST_UNITY=1): these files' file-local helpers share names.
set_source_files_properties(test_blocks.cpp test_bonds.cpp test_dem_checkpoint.cpp PROPERTIES
                            SKIP_UNITY_BUILD_INCLUSION ON)
# The slow verification case (not in `validate --fast`): the 1331-block stack at rest.
add_validate_test(dem.stack_at_rest)
# COST: a fresh build folder has no timings; the longest tests start first (no lone tail).
set_tests_properties(validate.dem.stack_at_rest PROPERTIES LABELS slow TIMEOUT 1800 COST 100)
# A short DEM run through the CLI: the throw of the stack, with its VTK series and summary.
add_test(NAME cli.run_dem_throw COMMAND ${CMAKE_COMMAND} -DUWB=${UWB}
         -DCASE=${PROJECT_SOURCE_DIR}/cases/dem_throw_short.toml -DOUT=${CMAKE_CURRENT_BINARY_DIR}/run_dem_throw
         "-DKEYS=sphere_steps_per_s;rebuilds;max_displacement_mm"
         -P ${PROJECT_SOURCE_DIR}/tests/run_case.cmake)
# Known failure, kept visible: the elastic cube gas gains 5e-3 of its energy (limit 1e-3): the
# face contact's weights follow the overlap area without the matching lateral force
# (docs/theory.md, "Flat-faced blocks", phase 2). scripts/test.sh leaves the label out.
add_validate_test(dem.block_gas)
set_tests_properties(validate.dem.block_gas PROPERTIES LABELS known_failure)
# The DEM over MPI ranks against the same system on one, on 1 to 4 ranks.
add_executable(uwblast_dem_ranks_tests test_dem_ranks.cpp ${PROJECT_SOURCE_DIR}/tests/parallel/mpi_main.cpp)
target_link_libraries(uwblast_dem_ranks_tests PRIVATE uwblast_dem GTest::gtest)
add_mpi_tests(dem.ranks uwblast_dem_ranks_tests)
# 1 rank in the Release run only too (60 s sanitized): 2 ranks run every path sanitized.
set_tests_properties(dem.ranks_np1 PROPERTIES LABELS "mpi;slow")
