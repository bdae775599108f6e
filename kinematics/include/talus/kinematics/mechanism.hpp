#pragma once
// The plain model every algorithm works on (as Pinocchio's Model): joint positions and limits, in SI units,
// built once from a DeviceProfile.
#include <optional>

#include <Eigen/Core>

#include "talus/kinematics/device_profile.hpp"

namespace talus::kinematics {

struct Mechanism {
    Eigen::Matrix3d base_joints_m;      // columns A_1..A_3, eq. (2)
    Eigen::Matrix3d platform_joints_m;  // columns B_1..B_3 in the platform frame, eq. (3) (+ offset)
    double stroke_min_m = 0.0;
    double stroke_max_m = 0.0;
    Eigen::Vector3d pivot_m = Eigen::Vector3d::Zero();  // where the device's platform centre stays
    std::optional<double> universal_joint_max_rad;
    std::optional<double> spherical_joint_max_rad;
    std::optional<double> max_actuator_speed_m_s;
    /// The actuators' force rating, and the loads a session puts on the platform (session_leg_force.hpp):
    /// what validation and the driver-side limiter hold every pose to.
    std::optional<double> max_actuator_force_n;
    LoadCases load_cases{};
    /// The ankle's axis above the foot plate (the profile's, or the default), and the most it may move from
    /// its neutral place (ankle_axis_shift.hpp): a clinical limit, which plan validation holds every pose to.
    double ankle_axis_height_m = kDefaultAnkleAxisHeight_m;
    std::optional<double> ankle_shift_max_m;
};

Mechanism make_mechanism(const DeviceProfile& profile);

}  // namespace talus::kinematics
