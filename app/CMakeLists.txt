add_executable(uwblast main.cpp registry.cpp)
target_link_libraries(uwblast PRIVATE uwblast_scenario CLI11::CLI11 OpenMP::OpenMP_CXX)
