#pragma once
#include <span>

#include "talus/kinematics/mechanism.hpp"
#include "talus/kinematics/pose.hpp"

namespace talus::kinematics {

enum class IkMethod { kGeometric, kScrew };

/// Lengths for many poses at once; lengths.size() must equal poses.size() (throws std::invalid_argument).
void inverse_kinematics_batch(const Mechanism& mechanism, std::span<const Pose> poses,
                              std::span<LegLengths> lengths, IkMethod method = IkMethod::kGeometric);

}  // namespace talus::kinematics
