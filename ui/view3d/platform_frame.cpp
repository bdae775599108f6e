#include "view3d/platform_frame.hpp"

#include <algorithm>

#include "talus/kinematics/angles.hpp"
#include "talus/kinematics/device_pose.hpp"
#include "talus/kinematics/rotation.hpp"

namespace talus::ui {

PlatformFrame platform_frame(const kinematics::Mechanism& mechanism, const Eigen::Vector3d& angles_deg) {
    PlatformFrame frame;
    frame.angles_deg = angles_deg;
    frame.pivot_m = mechanism.pivot_m;
    const kinematics::Angles angles_rad =
        kinematics::angles_from_degrees(angles_deg.x(), angles_deg.y(), angles_deg.z());
    const kinematics::Pose pose = kinematics::device_pose(mechanism, angles_rad);
    frame.check = kinematics::check_pose(mechanism, pose);
    frame.finite = pose.is_finite();
    if (!frame.finite) {
        return frame;
    }
    frame.rotation = kinematics::rotation_matrix(angles_rad);
    const double stroke_m = mechanism.stroke_max_m - mechanism.stroke_min_m;
    for (int i = 0; i < 3; ++i) {
        auto& leg = frame.legs[static_cast<std::size_t>(i)];
        leg.base_joint_m = mechanism.base_joints_m.col(i);
        leg.platform_joint_m = mechanism.pivot_m + frame.rotation * mechanism.platform_joints_m.col(i);
        leg.length_m = frame.check.lengths_m[i];
        leg.stroke_fraction = stroke_m > 0.0 ? (leg.length_m - mechanism.stroke_min_m) / stroke_m : 0.0;
    }
    return frame;
}

double stroke_margin(double stroke_fraction) {
    return std::min(stroke_fraction, 1.0 - stroke_fraction);
}

}  // namespace talus::ui
