# The device layer: moving the platform. Qt Core and SerialPort only; no widgets, no records store (a run's
# log is the RunLog interface, which the layer above implements over the store).
#   protocol/   the line protocol's frames, codec and framer (PROTOCOL.md)
#   drivers/    the Driver interface, ProtocolDriver over a Link (loopback or serial), make_driver
#   safety/     the independent limiter and the host's distrust of the device (answers, feedback, floods)
#   sim/        the simulated platform behind the loopback link and talus-devsim
#   streaming/  the Streamer that paces a trajectory on its own thread, and its pieces
add_library(talus_device STATIC
  src/protocol/crc16.cpp
  src/protocol/frame_codec.cpp
  src/protocol/line_framer.cpp
  src/protocol/device_status.cpp
  src/drivers/driver.cpp
  src/drivers/await_halt.cpp
  src/drivers/protocol_driver.cpp
  src/drivers/loopback_link.cpp
  src/drivers/serial_link.cpp
  src/drivers/device_choice.cpp
  src/safety/safety_limits.cpp
  src/safety/safety_limiter.cpp
  src/safety/sent_frame.cpp
  src/safety/pending_answers.cpp
  src/safety/feedback_judge.cpp
  src/safety/queue_invariants.cpp
  src/safety/halt_confirmation.cpp
  src/safety/motion_following.cpp
  src/safety/corrupted_lines.cpp
  src/sim/simulated_actuators.cpp
  src/sim/simulated_faults.cpp
  src/sim/simulated_device.cpp
  src/sim/timed_queue.cpp
  src/streaming/measured_poses.cpp
  src/streaming/pacer.cpp
  src/streaming/clock_sync.cpp
  src/streaming/glide.cpp
  src/streaming/trajectory_cursor.cpp
  src/streaming/jog.cpp
  src/streaming/streamer_state.cpp
  src/streaming/streamer.cpp
)
target_include_directories(talus_device PUBLIC include PRIVATE src)
target_link_libraries(talus_device
  PUBLIC talus_plans talus_kinematics Qt6::Core
  PRIVATE Qt6::SerialPort Threads::Threads)
