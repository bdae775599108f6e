#pragma once
// Does the device reach every combination of the clinical range, and with how much stroke to spare?
// The whole box psi x theta x phi is sampled on a grid (corners included), not only each axis alone, because
// the worst leg length of a 3-UPS platform is found at combined movements.
#include <array>
#include <cstdint>
#include <optional>
#include <vector>

#include <Eigen/Core>

#include "talus/kinematics/device_profile.hpp"
#include "talus/kinematics/mechanism.hpp"
#include "talus/kinematics/pose_check.hpp"

namespace talus::kinematics {

struct RangeOfMotionReport {
    RangeOfMotion range;
    double grid_step_deg = 0.0;
    std::int64_t poses_checked = 0;
    std::int64_t poses_unreachable = 0;
    bool covered() const { return poses_unreachable == 0; }
    /// min over the box of min_i min(l_i - stroke_min, stroke_max - l_i); negative when not covered.
    double min_stroke_spare_m = 0.0;
    Eigen::Vector3d tightest_pose_deg = Eigen::Vector3d::Zero();
    double min_length_m = 0.0;
    double max_length_m = 0.0;
    /// The first unreachable pose found and why, when not covered.
    std::optional<Eigen::Vector3d> first_unreachable_deg;
    std::vector<PoseViolation> first_unreachable_violations;
    /// Per axis alone (others zero): is the whole axis range reachable.
    std::array<bool, 3> axis_alone_covered{};
};

RangeOfMotionReport check_range_of_motion(const Mechanism& mechanism, const RangeOfMotion& range,
                                          double grid_step_deg = 1.0);

}  // namespace talus::kinematics
