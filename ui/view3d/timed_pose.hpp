#pragma once
// One sample of a pose over time, as the 3D view plays it back: what a plan's trajectory or a logged run
// reduces to once it is only about where the platform points.
#include <optional>
#include <vector>

#include <Eigen/Core>

#include "talus/sessions/replay.hpp"
#include "talus/sessions/trajectory.hpp"

namespace talus::ui {

struct TimedPose {
    double time_s = 0.0;
    Eigen::Vector3d angles_deg = Eigen::Vector3d::Zero();  // commanded psi, theta, phi (pose.hpp)
    /// What the device measured at this sample, when it did (replays of logged runs).
    std::optional<Eigen::Vector3d> measured_deg;
};

std::vector<TimedPose> timed_poses(const sessions::Trajectory& trajectory);
std::vector<TimedPose> timed_poses(const sessions::RunReplay& replay);

}  // namespace talus::ui
