# Session plans, their trajectories and validation, and the SQLite store: plain C++20, no Qt.
add_library(talus_sessions STATIC
  src/exercise.cpp
  src/patient.cpp
  src/run_record.cpp
  src/run_event.cpp
  src/plan_fields_check.cpp
  src/plan_json.cpp
  src/motion_timing.cpp
  src/trajectory_segments.cpp
  src/trajectory.cpp
  src/plan_validation.cpp
  src/utf8_text.cpp
  src/case_folding.cpp
  src/stored_text.cpp
  src/private_files.cpp
  src/statement.cpp
  src/schema.cpp
  src/session_store.cpp
  src/database_check.cpp
  src/run_recovery_file.cpp
  src/sample_writer.cpp
  src/run_recovery.cpp
  src/run_log_space.cpp
  src/run_recorder.cpp
  src/replay.cpp
  src/patient_progress.cpp
)
target_include_directories(talus_sessions PUBLIC include)
target_link_libraries(talus_sessions
  PUBLIC talus_kinematics
  PUBLIC Threads::Threads
  PRIVATE nlohmann_json::nlohmann_json SQLite::SQLite3)
