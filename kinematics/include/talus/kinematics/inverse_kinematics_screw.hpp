#pragma once
#include <Eigen/Core>

#include "talus/kinematics/mechanism.hpp"
#include "talus/kinematics/pose.hpp"

namespace talus::kinematics {

/// Eq. (5): the unit direction S_i of each leg's screw, as columns.
Eigen::Matrix3d leg_screw_directions(const Mechanism& mechanism, const Pose& pose);
/// Eq. (6): l_i = S_i . L_i, the leg vector projected on its own screw axis.
LegLengths inverse_kinematics_screw(const Mechanism& mechanism, const Pose& pose);

}  // namespace talus::kinematics
