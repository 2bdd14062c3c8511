# Unit tests of the DEM library (src/dem) and a reader test of its ParaView output.
add_executable(uwblast_dem_tests test_dem.cpp test_dem_io.cpp)
target_link_libraries(uwblast_dem_tests PRIVATE uwblast_dem GTest::gtest_main OpenMP::OpenMP_CXX)
gtest_discover_tests(uwblast_dem_tests DISCOVERY_TIMEOUT 60)
