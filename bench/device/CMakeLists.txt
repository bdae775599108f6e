# Pacing jitter of the streamer at 100/200/500 Hz, idle and with the other core loaded.
add_executable(talus_device_bench bench_pacing.cpp)
target_link_libraries(talus_device_bench PRIVATE talus_device talus_clinic talus_resources benchmark::benchmark Qt6::Core)
# Host stalls (SIGSTOP from a child) against talus-devsim, protocol version 1 and 2 side by side: what the
# simulated actuators executed against what the host commanded. Needs the test support library.
if(TARGET talus_test_support)
  add_executable(talus_host_stall_bench bench_host_stalls.cpp)
  target_link_libraries(talus_host_stall_bench PRIVATE talus_test_support talus_device benchmark::benchmark Qt6::Core)
  add_dependencies(talus_host_stall_bench talus-devsim)
endif()
