# The device layer: codec, limiter, simulated device, the streamer in-process, and end to end through
# talus-devsim on a pseudo-terminal and through talus-cli run.
add_executable(talus_device_tests
  main.cpp
  test_support.cpp
  test_frame_codec.cpp
  test_pacing_pieces.cpp
  test_safety_limiter.cpp
  test_simulated_device.cpp
  test_streamer.cpp
  test_valid_plans_play.cpp
  test_serial_end_to_end.cpp
  test_run_command.cpp
  test_device_choice.cpp
  test_lying_device.cpp
  test_device_trust.cpp
)
target_link_libraries(talus_device_tests PRIVATE talus_device talus_resources nlohmann_json::nlohmann_json
                      Qt6::Core GTest::gtest)
target_compile_definitions(talus_device_tests PRIVATE
  TALUS_DEVSIM_PATH="$<TARGET_FILE:talus-devsim>"
  TALUS_CLI_PATH="$<TARGET_FILE:talus-cli>")
add_dependencies(talus_device_tests talus-devsim talus-cli)
# The end-to-end tests start children and share the machine: run them one at a time.
gtest_discover_tests(talus_device_tests DISCOVERY_TIMEOUT 60 PROPERTIES RUN_SERIAL TRUE TIMEOUT 120)
