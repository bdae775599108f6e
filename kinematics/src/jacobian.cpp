#include "talus/kinematics/jacobian.hpp"

#include <cmath>
#include <limits>

#include <Eigen/Geometry>
#include <Eigen/LU>
#include <Eigen/SVD>

#include "talus/kinematics/leg_vectors.hpp"
#include "talus/kinematics/rotation.hpp"

namespace talus::kinematics {

Eigen::Matrix3d position_jacobian(const Mechanism& mechanism, const Pose& pose) {
    // dl_i/dp = L_i^T / |L_i|: each row is the leg's unit screw direction, eq. (5).
    return leg_vectors(mechanism, pose).colwise().normalized().transpose();
}

LegLengths lengths_with_orientation_jacobian(const Mechanism& mechanism, const Pose& pose,
                                             Eigen::Matrix3d& jacobian) {
    std::array<Eigen::Matrix3d, 3> partials;
    const Eigen::Matrix3d rotation = rotation_with_partials(pose.angles_rad, partials);
    const Eigen::Matrix3d legs =
        (rotation * mechanism.platform_joints_m - mechanism.base_joints_m).colwise() + pose.position_m;
    const LegLengths lengths = legs.colwise().norm().transpose();
    for (int axis = 0; axis < 3; ++axis) {
        // d(L_i)/dq = dR/dq * B_i, and dl_i/dq = S_i . d(L_i)/dq.
        const Eigen::Matrix3d moved = partials[axis] * mechanism.platform_joints_m;
        jacobian.col(axis) = (legs.cwiseProduct(moved).colwise().sum().transpose()).cwiseQuotient(lengths);
    }
    return lengths;
}

Eigen::Matrix3d orientation_jacobian(const Mechanism& mechanism, const Pose& pose) {
    Eigen::Matrix3d jacobian;
    lengths_with_orientation_jacobian(mechanism, pose, jacobian);
    return jacobian;
}

Eigen::Matrix3d angular_velocity_jacobian(const Mechanism& mechanism, const Pose& pose) {
    const Eigen::Matrix3d legs = leg_vectors(mechanism, pose);
    const Eigen::Matrix3d arms = rotation_matrix(pose.angles_rad) * mechanism.platform_joints_m;
    Eigen::Matrix3d jacobian;
    for (int i = 0; i < 3; ++i) {
        jacobian.row(i) = arms.col(i).cross(legs.col(i).normalized()).transpose();
    }
    return jacobian;
}

Conditioning conditioning(const Eigen::Matrix3d& jacobian) {
    const Eigen::JacobiSVD<Eigen::Matrix3d> svd(jacobian);
    const Eigen::Vector3d sigma = svd.singularValues();
    Conditioning result;
    result.determinant = jacobian.determinant();
    result.condition_number = sigma[2] > 0.0 ? sigma[0] / sigma[2] : std::numeric_limits<double>::infinity();
    return result;
}

}  // namespace talus::kinematics
