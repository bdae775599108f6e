# The clinic's use cases without a widget (GoogleTest with a QCoreApplication): the clinic, the run service
# on the simulated device, the plan document, and talus-cli run going through the same service.
find_package(Qt6 6.4 REQUIRED COMPONENTS Test)
add_executable(talus_clinic_tests
  main.cpp
  streamer_options_for_test.cpp
  measurement_watch_test.cpp
  homing_watch_test.cpp
  pose_verdict_test.cpp
  profile_loosening_test.cpp
  run_service_test.cpp
  jog_test.cpp
  pain_during_run_test.cpp
  clinic_test.cpp
  cli_run_test.cpp
  plan_document_test.cpp
  violation_stretch_test.cpp
  accounts_test.cpp
  audit_trail_test.cpp
  audit_witness_test.cpp
  waiting_run_log_test.cpp
)
target_link_libraries(talus_clinic_tests PRIVATE talus_clinic talus_test_support talus_resources Qt6::Test GTest::gtest
  SQLite::SQLite3)
# talus-devsim plays a device that stalls, for the latch a fault leaves.
target_compile_definitions(talus_clinic_tests PRIVATE TALUS_CLI_PATH="$<TARGET_FILE:talus-cli>"
                                                      TALUS_DEVSIM_PATH="$<TARGET_FILE:talus-devsim>")
add_dependencies(talus_clinic_tests talus-cli talus-devsim)
# The runs share the machine with the rest of the suites: one at a time, like the device's end-to-end tests.
gtest_discover_tests(talus_clinic_tests DISCOVERY_TIMEOUT 60 TEST_FILTER "-*/Postgres:*Postgres*.*"
                     PROPERTIES RUN_SERIAL TRUE TIMEOUT 240 LABELS clinic)
talus_add_postgres_tests(talus_clinic_tests RUN_SERIAL TRUE)
