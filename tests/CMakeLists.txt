# One folder of GoogleTest suites per part of the program; each registers its tests with ctest.
include(GoogleTest)

# The store's suites run on both backends (support/store_backends.hpp). ctest lists each SQLite test on its
# own; the PostgreSQL half of a test program is one ctest entry, run under pg_virtualenv (postgresql-common),
# which starts one throwaway PostgreSQL 15 cluster for the whole program and drops it after. Without
# pg_virtualenv the entry still runs, and fails, saying there is no server: never a silent skip.
find_program(PG_VIRTUALENV pg_virtualenv)
function(talus_add_postgres_tests target)
  if(PG_VIRTUALENV)
    set(launcher ${PG_VIRTUALENV} -v 15)
  endif()
  add_test(NAME ${target}_postgres
    COMMAND ${launcher} $<TARGET_FILE:${target}> --gtest_filter=*/Postgres:*Postgres*.*)
  # As root, pg_virtualenv names its cluster 15/regress and refuses to start a second one beside it.
  set_tests_properties(${target}_postgres PROPERTIES LABELS postgres TIMEOUT 900 RESOURCE_LOCK pg_virtualenv
                                                     ${ARGN})
endfunction()
add_subdirectory(support)
foreach(part kinematics cli sessions device clinic)
  add_subdirectory(${part})
endforeach()
if(TALUS_BUILD_UI)
  add_subdirectory(ui)
endif()

# Each library includes only the layers below it.
add_test(NAME layers_point_down
  COMMAND ${CMAKE_COMMAND} -DROOT=${PROJECT_SOURCE_DIR} -P ${CMAKE_CURRENT_SOURCE_DIR}/layers_point_down.cmake)
