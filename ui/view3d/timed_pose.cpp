#include "view3d/timed_pose.hpp"

#include "talus/kinematics/angles.hpp"

namespace talus::ui {

namespace {
Eigen::Vector3d in_degrees(const kinematics::Angles& angles_rad) {
    return angles_rad.unaryExpr([](double a) { return kinematics::degrees(a); });
}
}  // namespace

std::vector<TimedPose> timed_poses(const sessions::Trajectory& trajectory) {
    std::vector<TimedPose> poses;
    poses.reserve(trajectory.samples.size());
    for (const auto& sample : trajectory.samples) {
        poses.push_back({sample.t_s, in_degrees(sample.angles_rad), std::nullopt});
    }
    return poses;
}

std::vector<TimedPose> timed_poses(const sessions::RunReplay& replay) {
    std::vector<TimedPose> poses;
    poses.reserve(replay.samples().size());
    for (const auto& sample : replay.samples()) {
        std::optional<Eigen::Vector3d> measured;
        if (sample.measured_angles_rad) {
            measured = in_degrees(*sample.measured_angles_rad);
        }
        poses.push_back({sample.commanded.t_s, in_degrees(sample.commanded.angles_rad), measured});
    }
    return poses;
}

}  // namespace talus::ui
