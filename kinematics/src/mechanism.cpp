#include "talus/kinematics/mechanism.hpp"

#include <cmath>

#include "talus/kinematics/angles.hpp"
#include "talus/kinematics/device_profile_json.hpp"

namespace talus::kinematics {
namespace {

// Eq. (2)-(3): three joints on a circle at 0, 120 and 240 degrees (plus an offset), z = 0.
Eigen::Matrix3d joints_on_circle(double radius_m, double offset_deg) {
    Eigen::Matrix3d joints;
    for (int i = 0; i < 3; ++i) {
        const double angle = radians(120.0 * i + offset_deg);
        joints.col(i) = Eigen::Vector3d(radius_m * std::cos(angle), radius_m * std::sin(angle), 0.0);
    }
    return joints;
}

}  // namespace

Mechanism make_mechanism(const DeviceProfile& profile) {
    validate_device_profile(profile);
    Mechanism mechanism;
    mechanism.base_joints_m = joints_on_circle(profile.base_radius_m, 0.0);
    mechanism.platform_joints_m =
        joints_on_circle(profile.platform_radius_m, profile.platform_joint_offset_deg);
    mechanism.stroke_min_m = profile.stroke_min_m;
    mechanism.stroke_max_m = profile.stroke_max_m;
    mechanism.pivot_m = Eigen::Vector3d(0.0, 0.0, profile.pivot_height_m);
    if (profile.universal_joint_max_deg) {
        mechanism.universal_joint_max_rad = radians(*profile.universal_joint_max_deg);
    }
    if (profile.spherical_joint_max_deg) {
        mechanism.spherical_joint_max_rad = radians(*profile.spherical_joint_max_deg);
    }
    mechanism.max_actuator_speed_m_s = profile.max_actuator_speed_m_s;
    mechanism.max_actuator_force_n = profile.max_actuator_force_n;
    mechanism.load_cases = profile.effective_load_cases();
    mechanism.ankle_axis_height_m = profile.effective_ankle_axis_height_m();
    mechanism.ankle_shift_max_m = profile.ankle_shift_max_m;
    return mechanism;
}

}  // namespace talus::kinematics
