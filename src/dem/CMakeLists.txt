# The DEM: clumps, contact laws (laws/, one header per model), walls, sleeping, fills, its
# case-file section, and the flat-faced block's contact geometry (shape/). Sources are globbed.
file(GLOB UWBLAST_DEM_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp
     ${CMAKE_CURRENT_SOURCE_DIR}/shape/*.cpp)
add_library(uwblast_dem ${UWBLAST_DEM_SOURCES})
target_include_directories(uwblast_dem PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(uwblast_dem PUBLIC uwblast_core uwblast_parallel PRIVATE OpenMP::OpenMP_CXX Eigen3::Eigen)
