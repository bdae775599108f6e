#include "talus/kinematics/joint_angles.hpp"

#include <algorithm>
#include <cmath>

#include "talus/kinematics/leg_vectors.hpp"
#include "talus/kinematics/rotation.hpp"

namespace talus::kinematics {
namespace {

Eigen::Vector3d angles_against(const Eigen::Matrix3d& legs, const Eigen::Vector3d& normal) {
    Eigen::Vector3d angles;
    for (int i = 0; i < 3; ++i) {
        const double cosine = legs.col(i).dot(normal) / legs.col(i).norm();
        angles[i] = std::acos(std::clamp(cosine, -1.0, 1.0));
    }
    return angles;
}

}  // namespace

Eigen::Vector3d universal_joint_angles(const Mechanism& mechanism, const Pose& pose) {
    return angles_against(leg_vectors(mechanism, pose), Eigen::Vector3d::UnitZ());
}

Eigen::Vector3d spherical_joint_angles(const Mechanism& mechanism, const Pose& pose) {
    const Eigen::Vector3d platform_normal = rotation_matrix(pose.angles_rad).col(2);
    return angles_against(leg_vectors(mechanism, pose), platform_normal);
}

}  // namespace talus::kinematics
