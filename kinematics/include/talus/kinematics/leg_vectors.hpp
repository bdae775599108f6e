#pragma once
#include <Eigen/Core>

#include "talus/kinematics/mechanism.hpp"
#include "talus/kinematics/pose.hpp"

namespace talus::kinematics {

/// Eq. (1): columns L_i = p + R * B_i - A_i, from each base joint to its platform joint.
Eigen::Matrix3d leg_vectors(const Mechanism& mechanism, const Pose& pose);

}  // namespace talus::kinematics
