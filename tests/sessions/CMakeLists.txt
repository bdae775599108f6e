# sessions/: plans, trajectories and validation (plans/); the store, the sample writer, replay (records/).
add_executable(talus_sessions_tests
  plans/plan_json_test.cpp
  plans/trajectory_test.cpp
  plans/plan_validation_test.cpp
  plans/plan_limits_test.cpp
  plans/step_speed_validation_test.cpp
  plans/protocol_templates_test.cpp
  plans/apply_suggestion_test.cpp
  plans/foot_side_validation_test.cpp
  plans/ankle_shift_validation_test.cpp
  records/session_store_test.cpp
  records/run_foot_side_test.cpp
  records/sample_writer_test.cpp
  records/run_recorder_test.cpp
  records/replay_test.cpp
  records/store_files_test.cpp
  records/patient_text_test.cpp
  records/database_check_test.cpp
  records/full_disk_test.cpp
  records/pain_records_test.cpp
  records/run_summary_test.cpp
  records/cait_test.cpp
  records/patient_ankle_axis_test.cpp
  records/store_location_test.cpp
  records/schema_twins_test.cpp
  records/shared_server_test.cpp
  records/server_outage_test.cpp
  records/sample_writer_deadline_test.cpp
  records/run_recovery_test.cpp
)
# The records tests build broken and old databases with the store's own private schema code.
target_include_directories(talus_sessions_tests PRIVATE ${PROJECT_SOURCE_DIR}/sessions/records/src)
target_compile_definitions(talus_sessions_tests PRIVATE TALUS_RESOURCE_DIR="${TALUS_RESOURCE_DIR}")
target_link_libraries(talus_sessions_tests PRIVATE
  talus_records talus_test_support talus_resources GTest::gtest_main SQLite::SQLite3 PkgConfig::LIBPQ
  nlohmann_json::nlohmann_json)
gtest_discover_tests(talus_sessions_tests DISCOVERY_TIMEOUT 60 TEST_FILTER "-*/Postgres:*Postgres*.*")
talus_add_postgres_tests(talus_sessions_tests)
