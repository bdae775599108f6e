# The device layer, folder by folder (protocol, drivers, safety, sim, streaming): codec, limiter, the host's
# distrust of a lying device, the simulated device, the streamer in-process, and end to end through
# talus-devsim on a pseudo-terminal and through talus-cli run.
add_executable(talus_device_tests
  main.cpp
  protocol/frame_codec_test.cpp
  drivers/device_choice_test.cpp
  drivers/serial_end_to_end_test.cpp
  drivers/host_stall_end_to_end_test.cpp
  safety/safety_limiter_test.cpp
  safety/device_trust_test.cpp
  safety/lying_device_test.cpp
  safety/queue_invariants_test.cpp
  safety/halt_confirmation_test.cpp
  safety/motion_following_test.cpp
  safety/unconfirmed_halt_test.cpp
  safety/motion_lies_test.cpp
  safety/clock_and_link_lies_test.cpp
  sim/simulated_device_test.cpp
  sim/simulated_device_queue_test.cpp
  streaming/pacing_pieces_test.cpp
  streaming/clock_sync_test.cpp
  streaming/streamer_test.cpp
  streaming/valid_plans_play_test.cpp
  streaming/run_command_test.cpp
  streaming/timed_queue_run_test.cpp
  streaming/speed_override_test.cpp
  streaming/jog_test.cpp
  streaming/tracking_bound_test.cpp
)
target_link_libraries(talus_device_tests PRIVATE talus_device talus_test_support talus_resources
                      nlohmann_json::nlohmann_json Qt6::Core GTest::gtest)
target_compile_definitions(talus_device_tests PRIVATE
  TALUS_DEVSIM_PATH="$<TARGET_FILE:talus-devsim>"
  TALUS_CLI_PATH="$<TARGET_FILE:talus-cli>")
add_dependencies(talus_device_tests talus-devsim talus-cli)
# The end-to-end tests start children and share the machine: run them one at a time.
gtest_discover_tests(talus_device_tests DISCOVERY_TIMEOUT 60 PROPERTIES RUN_SERIAL TRUE TIMEOUT 120)
