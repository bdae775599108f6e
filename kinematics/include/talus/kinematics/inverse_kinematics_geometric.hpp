#pragma once
#include "talus/kinematics/mechanism.hpp"
#include "talus/kinematics/pose.hpp"

namespace talus::kinematics {

/// Eq. (4): l_i = |p + R * B_i - A_i|.
LegLengths inverse_kinematics_geometric(const Mechanism& mechanism, const Pose& pose);

}  // namespace talus::kinematics
