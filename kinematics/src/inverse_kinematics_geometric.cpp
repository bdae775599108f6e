#include "talus/kinematics/inverse_kinematics_geometric.hpp"

#include "talus/kinematics/leg_vectors.hpp"

namespace talus::kinematics {

LegLengths inverse_kinematics_geometric(const Mechanism& mechanism, const Pose& pose) {
    return leg_vectors(mechanism, pose).colwise().norm().transpose();
}

}  // namespace talus::kinematics
