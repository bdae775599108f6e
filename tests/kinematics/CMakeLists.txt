# Unit and property tests of the kinematics core, against the paper's equations and numbers.
add_executable(talus_kinematics_tests
  random_mechanisms.cpp
  device_profile_json_test.cpp
  json_reader_test.cpp
  inverse_kinematics_test.cpp
  jacobian_test.cpp
  statics_test.cpp
  session_leg_force_test.cpp
  ankle_axis_shift_test.cpp
  load_case_forces_test.cpp
  requirements_check_test.cpp
  forward_kinematics_test.cpp
  workspace_test.cpp
  singularities_test.cpp
  range_of_motion_check_test.cpp
  enum_names_test.cpp
  foot_side_test.cpp
)
target_compile_definitions(talus_kinematics_tests PRIVATE TALUS_RESOURCE_DIR="${TALUS_RESOURCE_DIR}")
target_link_libraries(talus_kinematics_tests PRIVATE talus_kinematics nlohmann_json::nlohmann_json GTest::gtest_main)
gtest_discover_tests(talus_kinematics_tests DISCOVERY_TIMEOUT 60)
