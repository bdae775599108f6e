#pragma once
#include <Eigen/Core>

#include "talus/kinematics/mechanism.hpp"
#include "talus/kinematics/pose.hpp"

namespace talus::kinematics {

/// Angle of each leg against the base normal (+z), what the universal joint at A_i must bend, radians.
Eigen::Vector3d universal_joint_angles(const Mechanism& mechanism, const Pose& pose);
/// Angle of each leg against the platform normal (R * z), what the spherical joint at B_i must bend.
Eigen::Vector3d spherical_joint_angles(const Mechanism& mechanism, const Pose& pose);

}  // namespace talus::kinematics
