# The distribution layer (decomposition, halo, redistribution) on 1 to 4 ranks.
add_executable(uwblast_parallel_tests mpi_main.cpp test_decomposition.cpp test_bisection.cpp
                                      test_exact_sum.cpp)
target_link_libraries(uwblast_parallel_tests PRIVATE uwblast_parallel GTest::gtest)
add_mpi_tests(parallel.decomposition uwblast_parallel_tests)
