# The kinematics core: plain C++20 on Eigen, no Qt. One algorithm per file, named after it.
add_library(talus_kinematics STATIC
  src/device_profile.cpp
  src/load_cases.cpp
  src/device_profile_json.cpp
  src/json_reader.cpp
  src/mechanism.cpp
  src/rotation.cpp
  src/leg_vectors.cpp
  src/inverse_kinematics_geometric.cpp
  src/inverse_kinematics_screw.cpp
  src/inverse_kinematics_batch.cpp
  src/jacobian.cpp
  src/forward_kinematics.cpp
  src/joint_angles.cpp
  src/pose_check.cpp
  src/foot_side.cpp
  src/axis_distribution.cpp
  src/workspace.cpp
  src/singularities.cpp
  src/range_of_motion_check.cpp
  src/statics.cpp
  src/session_leg_force.cpp
  src/ankle_axis_shift.cpp
  src/load_case_forces.cpp
  src/requirements_check.cpp
)
target_include_directories(talus_kinematics PUBLIC include)
target_link_libraries(talus_kinematics PUBLIC Eigen3::Eigen PRIVATE nlohmann_json::nlohmann_json Threads::Threads)
# The sweeps and FK are the hot paths; keep them optimised even in debug builds of the rest.
target_compile_options(talus_kinematics PRIVATE $<$<CONFIG:Debug>:-O2>)
