#include "talus/kinematics/leg_vectors.hpp"

#include "talus/kinematics/rotation.hpp"

namespace talus::kinematics {

Eigen::Matrix3d leg_vectors(const Mechanism& mechanism, const Pose& pose) {
    const Eigen::Matrix3d rotated = rotation_matrix(pose.angles_rad) * mechanism.platform_joints_m;
    return (rotated - mechanism.base_joints_m).colwise() + pose.position_m;
}

}  // namespace talus::kinematics
