#pragma once
// The device model: the platform turns about a fixed passive spherical joint (the pivot), so only the
// orientation is free and the position is always the pivot.
#include "talus/kinematics/mechanism.hpp"
#include "talus/kinematics/pose.hpp"

namespace talus::kinematics {

inline Pose device_pose(const Mechanism& mechanism, const Angles& angles_rad) {
    return {mechanism.pivot_m, angles_rad};
}

}  // namespace talus::kinematics
