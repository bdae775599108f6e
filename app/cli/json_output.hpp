#pragma once
// JSON shapes shared by several subcommands.
#include <nlohmann/json.hpp>

#include "talus/kinematics/axis_distribution.hpp"
#include "talus/kinematics/pose_check.hpp"

namespace talus::cli {

nlohmann::json to_json(const kinematics::PoseViolation& violation);
nlohmann::json to_json(const kinematics::AxisDistribution& distribution);
nlohmann::json vector_json(const Eigen::Vector3d& vector);

}  // namespace talus::cli
