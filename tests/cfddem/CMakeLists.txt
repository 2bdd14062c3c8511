# Tests of the coupled driver with the real fluid solver and DEM.
add_executable(uwblast_cfddem_tests test_coupled_checkpoint.cpp)
target_link_libraries(uwblast_cfddem_tests PRIVATE uwblast_cfddem GTest::gtest_main)
gtest_discover_tests(uwblast_cfddem_tests DISCOVERY_TIMEOUT 60 PROPERTIES ENVIRONMENT
  "LSAN_OPTIONS=suppressions=${CMAKE_CURRENT_SOURCE_DIR}/../fluid/lsan.supp:print_suppressions=0;ASAN_OPTIONS=fast_unwind_on_malloc=0")
# The driver over 1 to 4 ranks against the whole grid, with a re-partition half way.
add_executable(uwblast_cfddem_mpi_tests test_driver_ranks.cpp
               ${PROJECT_SOURCE_DIR}/tests/parallel/mpi_main.cpp)
target_link_libraries(uwblast_cfddem_mpi_tests PRIVATE uwblast_cfddem GTest::gtest)
add_mpi_tests(cfddem.ranks uwblast_cfddem_mpi_tests)
# (3 and 4 ranks in the Release run only, as add_mpi_tests says: 1 and 2 ranks run the same
# driver, coupler and DEM code sanitized, re-partition and checkpoint included.)
