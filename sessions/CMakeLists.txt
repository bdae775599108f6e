# What a clinician plans and what is kept, as two libraries, so that the device layer can use plans without
# the store (and without SQLite):
#   plans/    talus_plans: exercises and plans, their JSON and field ranges, their expansion into a trajectory,
#             per-sample validation, and the values a run produces (samples, measurements, events, outcome).
#             Plain C++20, no Qt.
#   records/  talus_records: patients, assessments and runs in SQLite or PostgreSQL (libpq), the background
#             sample writer, replay,
#             progress, database checks and recovery files. Plain C++20, no Qt.
add_library(talus_plans STATIC
  plans/src/exercise.cpp
  plans/src/run_outcome.cpp
  plans/src/run_event.cpp
  plans/src/run_event_code.cpp
  plans/src/plan_fields_check.cpp
  plans/src/plan_text_check.cpp
  plans/src/plan_json.cpp
  plans/src/motion_timing.cpp
  plans/src/trajectory_segments.cpp
  plans/src/trajectory.cpp
  plans/src/limit.cpp
  plans/src/plan_field.cpp
  plans/src/apply_suggestion.cpp
  plans/src/pose_limits.cpp
  plans/src/plan_suggestions.cpp
  plans/src/violation_wording.cpp
  plans/src/validation_report_json.cpp
  plans/src/range_limits.cpp
  plans/src/plan_validation.cpp
)
target_include_directories(talus_plans PUBLIC plans/include)
target_link_libraries(talus_plans
  PUBLIC talus_kinematics Threads::Threads
  PRIVATE nlohmann_json::nlohmann_json)

add_library(talus_records STATIC
  records/src/patient.cpp
  records/src/run_record.cpp
  records/src/rom_assessment.cpp
  records/src/user_account.cpp
  records/src/utf8_text.cpp
  records/src/case_folding.cpp
  records/src/stored_text.cpp
  records/src/private_files.cpp
  records/src/store_location.cpp
  records/src/statement.cpp
  records/src/sqlite_connection.cpp
  records/src/postgres_connection.cpp
  records/src/schema.cpp
  records/src/session_store.cpp
  records/src/account_seal.cpp
  records/src/store_integrity.cpp
  records/src/login_attempt.cpp
  records/src/database_check.cpp
  records/src/run_recovery_file.cpp
  records/src/sample_writer.cpp
  records/src/run_recovery_contents.cpp
  records/src/run_recovery.cpp
  records/src/run_recovery_overlap.cpp
  records/src/run_log_space.cpp
  records/src/run_recorder.cpp
  records/src/replay.cpp
  records/src/event_args_json.cpp
  records/src/patient_progress.cpp
  records/src/run_summary.cpp
  records/src/pain_rating.cpp
  records/src/pain_records.cpp
  records/src/cait.cpp
  records/src/cait_records.cpp
  records/src/clinic_copy.cpp
)
target_include_directories(talus_records PUBLIC records/include)
target_link_libraries(talus_records
  PUBLIC talus_plans talus_kinematics Threads::Threads
  PRIVATE nlohmann_json::nlohmann_json SQLite::SQLite3 PkgConfig::LIBPQ)
