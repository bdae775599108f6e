#include "talus/kinematics/inverse_kinematics_screw.hpp"

#include "talus/kinematics/leg_vectors.hpp"

namespace talus::kinematics {

Eigen::Matrix3d leg_screw_directions(const Mechanism& mechanism, const Pose& pose) {
    return leg_vectors(mechanism, pose).colwise().normalized();
}

LegLengths inverse_kinematics_screw(const Mechanism& mechanism, const Pose& pose) {
    // The paper's eq. (21)-(23) expand this projection, with slips (eq. 23 mixes p_z into x terms); the
    // projection itself is what eq. (6) states.
    const Eigen::Matrix3d legs = leg_vectors(mechanism, pose);
    const Eigen::Matrix3d directions = legs.colwise().normalized();
    return directions.cwiseProduct(legs).colwise().sum().transpose();
}

}  // namespace talus::kinematics
