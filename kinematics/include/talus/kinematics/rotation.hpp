#pragma once
#include <array>

#include <Eigen/Core>

#include "talus/kinematics/pose.hpp"

namespace talus::kinematics {

/// R = Rz(psi) * Ry(theta) * Rx(phi).
Eigen::Matrix3d rotation_matrix(const Angles& angles_rad);
/// dR/dpsi, dR/dtheta, dR/dphi.
std::array<Eigen::Matrix3d, 3> rotation_partials(const Angles& angles_rad);
/// Both at once, from one set of sines and cosines (what FK needs at every Newton step).
Eigen::Matrix3d rotation_with_partials(const Angles& angles_rad, std::array<Eigen::Matrix3d, 3>& partials);

}  // namespace talus::kinematics
