# The clinic's use cases, for the console and talus-cli alike: the clinic (database, device profile,
# patient), the run service (the device and the run on it) and the plan document (the plan being composed,
# its undo steps, its file). Qt Core only: no widgets, no VTK.
set(CMAKE_AUTOMOC ON)
add_library(talus_clinic STATIC
  include/talus/clinic/accounts.hpp
  include/talus/clinic/audit_anchor.hpp
  include/talus/clinic/audit_trail.hpp
  include/talus/clinic/audit_witness.hpp
  include/talus/clinic/audit_witness_text.hpp
  include/talus/clinic/password_hash.hpp
  src/accounts.cpp
  src/audit_anchor.cpp
  src/audit_trail.cpp
  src/audit_witness.cpp
  src/audit_witness_text.cpp
  src/password_hash.cpp
  include/talus/clinic/clinic.hpp
  include/talus/clinic/device_setup.hpp
  include/talus/clinic/homing_watch.hpp
  include/talus/clinic/jog_direction.hpp
  include/talus/clinic/jog_request.hpp
  include/talus/clinic/jog_step_check.hpp
  include/talus/clinic/measured_pose.hpp
  include/talus/clinic/measurement_watch.hpp
  include/talus/clinic/plan_change.hpp
  include/talus/clinic/plan_document.hpp
  include/talus/clinic/plan_template.hpp
  include/talus/clinic/pose_verdict.hpp
  include/talus/clinic/pre_session_checklist.hpp
  include/talus/clinic/profile_authorisation.hpp
  include/talus/clinic/profile_loosening.hpp
  include/talus/clinic/run_ending.hpp
  include/talus/clinic/run_refusal.hpp
  include/talus/clinic/run_request.hpp
  include/talus/clinic/range_measurement.hpp
  include/talus/clinic/run_service.hpp
  include/talus/clinic/stop_latch.hpp
  include/talus/clinic/store_run_log.hpp
  include/talus/clinic/streamer_options_for.hpp
  include/talus/clinic/violation_stretch.hpp
  include/talus/clinic/waiting_run_log.hpp
  include/talus/clinic/wording.hpp
  src/clinic.cpp
  src/homing_watch.cpp
  src/jog_direction.cpp
  src/jog_step_check.cpp
  src/measurement_watch.cpp
  src/plan_document.cpp
  src/plan_file.cpp
  src/plan_file.hpp
  src/plan_template.cpp
  src/pose_verdict.cpp
  src/pre_session_checklist.cpp
  src/profile_authorisation.cpp
  src/profile_loosening.cpp
  src/range_measurement.cpp
  src/run_service.cpp
  src/run_service_jog.cpp
  src/streamer_options_for.cpp
  src/violation_stretch.cpp
  src/waiting_run_log.cpp
)
target_include_directories(talus_clinic PUBLIC include)
# libsodium: Argon2id password hashes and the audit trail's SHA-256 (accounts.hpp, audit_trail.hpp).
find_package(PkgConfig REQUIRED)
pkg_check_modules(SODIUM REQUIRED IMPORTED_TARGET libsodium)
target_link_libraries(talus_clinic
  PUBLIC talus_device talus_records talus_kinematics Qt6::Core
  PRIVATE talus_resources PkgConfig::SODIUM)

# The protocol templates, compiled in as :/protocols/<file>.json so that a plan can start from one anywhere.
file(GLOB TALUS_PROTOCOL_TEMPLATES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/resources/protocols/*.json)
if(TALUS_PROTOCOL_TEMPLATES)
  qt_add_resources(talus_clinic talus_protocol_templates
    PREFIX /protocols
    BASE ${PROJECT_SOURCE_DIR}/resources/protocols
    FILES ${TALUS_PROTOCOL_TEMPLATES})
endif()
