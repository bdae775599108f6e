# One folder of GoogleTest suites per part of the program; each registers its tests with ctest.
include(GoogleTest)
foreach(part kinematics cli sessions device clinic ui)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${part}/CMakeLists.txt)
    add_subdirectory(${part})
  endif()
endforeach()
