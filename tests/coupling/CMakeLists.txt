# Unit tests of the coupling library on small synthetic grids and prescribed flow fields.
add_executable(uwblast_coupling_tests test_kernel.cpp test_interpolation.cpp test_forces.cpp
               test_coupler.cpp test_added_mass.cpp test_subcycle.cpp
               test_case_section.cpp)
target_link_libraries(uwblast_coupling_tests PRIVATE uwblast_coupling GTest::gtest_main)
gtest_discover_tests(uwblast_coupling_tests DISCOVERY_TIMEOUT 60)
set_source_files_properties(test_added_mass.cpp PROPERTIES SKIP_UNITY_BUILD_INCLUSION ON)  # unity
# The coupler on each rank's part of a distributed grid, on 1 to 4 ranks.
add_executable(uwblast_coupling_mpi_tests test_coupler_ranks.cpp
               ${PROJECT_SOURCE_DIR}/tests/parallel/mpi_main.cpp)
target_link_libraries(uwblast_coupling_mpi_tests PRIVATE uwblast_coupling uwblast_parallel GTest::gtest)
add_mpi_tests(coupling.ranks uwblast_coupling_mpi_tests)
