# What the suites of every folder share, in one library: the shipped profiles, plans valid on them, scratch
# paths, a scratch run logged into a real store, a scratch clinic, the children the end-to-end tests start,
# and a wait that turns the Qt event loop. Suites include these as "support/NAME.hpp".
add_library(talus_test_support STATIC
  profiles.cpp
  plans.cpp
  temp_paths.cpp
  child_process.cpp
  scratch_run.cpp
  clinic_scratch.cpp
  store_fixtures.cpp
  store_backends.cpp
  loopback_host.cpp
  file_modes.cpp
  host_staller.cpp
  executed_motion.cpp
  stalled_run.cpp
  played_run.cpp
  held_database.cpp
)
target_include_directories(talus_test_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
# store_fixtures builds databases at old schema versions with the store's own private migrations.
target_include_directories(talus_test_support PRIVATE ${PROJECT_SOURCE_DIR}/sessions/records/src)
target_link_libraries(talus_test_support
  PUBLIC talus_clinic talus_device talus_records talus_plans talus_kinematics Qt6::Core GTest::gtest
  PRIVATE talus_resources SQLite::SQLite3 PkgConfig::LIBPQ)
# start_devsim starts the built simulator; the suites that call it depend on talus-devsim themselves.
target_compile_definitions(talus_test_support PRIVATE TALUS_DEVSIM_PATH="$<TARGET_FILE:talus-devsim>")
