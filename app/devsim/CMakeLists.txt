# talus-devsim: the simulated platform on a pseudo-terminal, for the serial driver's end-to-end tests and
# for watching a run without hardware.
add_executable(talus-devsim main.cpp pseudo_terminal.cpp)
target_link_libraries(talus-devsim PRIVATE talus_device talus_kinematics talus_resources)
