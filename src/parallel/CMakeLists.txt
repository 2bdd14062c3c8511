# Distribution, no physics: the MPI communicator, index boxes, the decomposition of a grid into
# one box per rank (Zoltan's recursive coordinate bisection, weighted by work) and the transfers
# between ranks' boxes (halo exchange, redistribution). It knows nothing of fluids or blocks.
file(GLOB UWBLAST_PARALLEL_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
find_package(Zoltan REQUIRED)
add_library(uwblast_parallel ${UWBLAST_PARALLEL_SOURCES})
target_include_directories(uwblast_parallel PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_include_directories(uwblast_parallel SYSTEM PRIVATE ${Zoltan_INCLUDE_DIRS} ${Zoltan_TPL_INCLUDE_DIRS})
target_link_directories(uwblast_parallel PRIVATE ${Zoltan_LIBRARY_DIRS})
target_link_libraries(uwblast_parallel PUBLIC MPI::MPI_CXX uwblast_core PRIVATE ${Zoltan_LIBRARIES})
