# Google Benchmark programs, one per part; the peer comparisons are scripts beside them.
foreach(part kinematics sessions device clinic ui)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${part}/CMakeLists.txt)
    add_subdirectory(${part})
  endif()
endforeach()
