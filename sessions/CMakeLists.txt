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
  src/statement.cpp
  src/session_store.cpp
  src/sample_writer.cpp
  src/run_recorder.cpp
  src/replay.cpp
  src/patient_progress.cpp
)
target_include_directories(talus_sessions PUBLIC include)
target_link_libraries(talus_sessions
  PUBLIC talus_kinematics
  PUBLIC Threads::Threads
  PRIVATE nlohmann_json::nlohmann_json SQLite::SQLite3)
