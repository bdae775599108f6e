# sessions/: plans, trajectories, validation, the store, the sample writer, replay.
add_executable(talus_sessions_tests
  test_profiles.cpp
  store_fixtures.cpp
  plan_json_test.cpp
  trajectory_test.cpp
  plan_validation_test.cpp
  plan_limits_test.cpp
  step_speed_validation_test.cpp
  protocol_templates_test.cpp
  session_store_test.cpp
  sample_writer_test.cpp
  run_recorder_test.cpp
  replay_test.cpp
  store_files_test.cpp
  patient_text_test.cpp
  database_check_test.cpp
  full_disk_test.cpp
)
target_include_directories(talus_sessions_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/../../sessions/src)
target_compile_definitions(talus_sessions_tests PRIVATE TALUS_RESOURCE_DIR="${TALUS_RESOURCE_DIR}")
target_link_libraries(talus_sessions_tests PRIVATE
  talus_sessions talus_resources GTest::gtest_main SQLite::SQLite3 nlohmann_json::nlohmann_json)
gtest_discover_tests(talus_sessions_tests DISCOVERY_TIMEOUT 60)
