# The device layer: drivers (simulated and serial, one line protocol), the safety limiter, the watchdog and
# the fixed-rate streamer. Qt Core and SerialPort only; no widgets.
add_library(talus_device STATIC
  src/crc16.cpp
  src/frame_codec.cpp
  src/line_framer.cpp
  src/device_status.cpp
  src/safety_limits.cpp
  src/safety_limiter.cpp
  src/sent_frame.cpp
  src/pending_answers.cpp
  src/feedback_judge.cpp
  src/measured_poses.cpp
  src/driver.cpp
  src/protocol_driver.cpp
  src/loopback_link.cpp
  src/serial_link.cpp
  src/simulated_actuators.cpp
  src/simulated_faults.cpp
  src/simulated_device.cpp
  src/device_choice.cpp
  src/pacer.cpp
  src/glide.cpp
  src/trajectory_cursor.cpp
  src/streamer_state.cpp
  src/streamer.cpp
)
target_include_directories(talus_device PUBLIC include)
target_link_libraries(talus_device
  PUBLIC talus_sessions talus_kinematics Qt6::Core
  PRIVATE Qt6::SerialPort Threads::Threads)
