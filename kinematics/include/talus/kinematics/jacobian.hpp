#pragma once
// Jacobians of the leg lengths, decoupled as in section III.A.3 of the paper.
#include <Eigen/Core>

#include "talus/kinematics/mechanism.hpp"
#include "talus/kinematics/pose.hpp"

namespace talus::kinematics {

/// dl_i/dp (row i = S_i^T).
Eigen::Matrix3d position_jacobian(const Mechanism& mechanism, const Pose& pose);
/// dl_i/d(psi, theta, phi), in metres per radian (row i = S_i^T * dR/dq * B_i).
Eigen::Matrix3d orientation_jacobian(const Mechanism& mechanism, const Pose& pose);
/// dl_i/d(omega), omega the platform's angular velocity in the base frame (row i = (R B_i x S_i)^T), metres
/// per radian. Unlike the Euler-angle Jacobian above it has no singularity of its own at theta = +-90 degrees
/// (gimbal lock), so it tells the mechanism's singular poses from the parametrisation's.
Eigen::Matrix3d angular_velocity_jacobian(const Mechanism& mechanism, const Pose& pose);
/// The leg lengths and the orientation Jacobian in one pass (what FK's Newton step needs).
LegLengths lengths_with_orientation_jacobian(const Mechanism& mechanism, const Pose& pose,
                                             Eigen::Matrix3d& jacobian);

struct Conditioning {
    double determinant = 0.0;
    /// sigma_max / sigma_min (2-norm); +infinity when sigma_min is zero.
    double condition_number = 0.0;
};
Conditioning conditioning(const Eigen::Matrix3d& jacobian);

}  // namespace talus::kinematics
