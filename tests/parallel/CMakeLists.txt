# The distribution layer (decomposition, halo, redistribution) on 1 to 4 ranks.
add_executable(uwblast_parallel_tests mpi_main.cpp test_decomposition.cpp test_bisection.cpp
                                      test_exact_sum.cpp)
target_link_libraries(uwblast_parallel_tests PRIVATE uwblast_parallel GTest::gtest)
add_mpi_tests(parallel.decomposition uwblast_parallel_tests)
# 3 and 4 ranks in the Release run only, as the other libraries' MPI tests (10 s sanitized,
# oversubscribed): 1 and 2 ranks run the same code sanitized.
set_tests_properties(parallel.decomposition_np3 parallel.decomposition_np4 PROPERTIES LABELS "mpi;slow")
