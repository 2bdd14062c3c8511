add_executable(uwblast main.cpp registry.cpp)
# The CLI parses options and dispatches (its cost is CLI11's headers): -O1, as the tests; the
# libraries it calls keep theirs.
target_compile_options(uwblast PRIVATE -O1)
target_link_libraries(uwblast PRIVATE uwblast_scenario CLI11::CLI11 OpenMP::OpenMP_CXX)
