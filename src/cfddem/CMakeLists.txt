# The coupled CFD–DEM time loop: the driver (one fluid step, then the DEM sub-steps with the
# exchanged forces), the adapter from the fluid solver and the DEM to the coupling's views
# (views.cpp), the [coupling] case section, and the coupling verification cases that need both
# solvers. Above coupling, dem and fluid; below scenario.
add_library(uwblast_cfddem driver.cpp driver_ranks.cpp views.cpp case_section.cpp solver_setup.cpp
            verification.cpp verify_prescribed.cpp verify_solvers.cpp verify_bed.cpp)
target_include_directories(uwblast_cfddem PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(uwblast_cfddem PUBLIC uwblast_core uwblast_dem uwblast_fluid uwblast_coupling)
