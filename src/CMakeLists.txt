# Each folder is one library with a narrow interface; see README "Architecture".
foreach(lib core parallel dem fluid coupling cfddem analysis scenario)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${lib}/CMakeLists.txt)
    add_subdirectory(${lib})
  endif()
endforeach()
