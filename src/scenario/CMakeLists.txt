# The case kinds (one NAME_case.cpp each, listed in registry.cpp), the blast's builders (blast/)
# and the field bench's design inputs (field/): they compose the physics libraries' sections and
# models into runs.
file(GLOB UWBLAST_SCENARIO_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp
     ${CMAKE_CURRENT_SOURCE_DIR}/blast/*.cpp ${CMAKE_CURRENT_SOURCE_DIR}/field/*.cpp)
add_library(uwblast_scenario ${UWBLAST_SCENARIO_SOURCES})
# Each kind defines its file-local schema() and run(): never merged in a unity build.
file(GLOB UWBLAST_SCENARIO_KINDS ${CMAKE_CURRENT_SOURCE_DIR}/*_case.cpp)
set_source_files_properties(${UWBLAST_SCENARIO_KINDS} PROPERTIES SKIP_UNITY_BUILD_INCLUSION ON)
target_include_directories(uwblast_scenario PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(uwblast_scenario PUBLIC uwblast_core uwblast_cfddem uwblast_analysis)
