add_library(uwblast_fluid grid.cpp rayleigh_plesset.cpp verification.cpp)
target_include_directories(uwblast_fluid PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(uwblast_fluid PUBLIC uwblast_core)
