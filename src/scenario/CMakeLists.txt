add_library(uwblast_scenario kind.cpp registry.cpp bubble_case.cpp
  blast/charge.cpp blast/bench.cpp)
target_include_directories(uwblast_scenario PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(uwblast_scenario PUBLIC uwblast_core uwblast_fluid uwblast_analysis)
