#pragma once
// Where every part of the platform is for one orientation: what the 3D scene draws and the status line says.
// Plain C++ on the kinematics core, so it is the same whether or not there is a display to render on.
#include <array>

#include <Eigen/Core>

#include "talus/kinematics/mechanism.hpp"
#include "talus/kinematics/pose_check.hpp"

namespace talus::ui {

struct LegFrame {
    Eigen::Vector3d base_joint_m = Eigen::Vector3d::Zero();      // A_i, the universal joint
    Eigen::Vector3d platform_joint_m = Eigen::Vector3d::Zero();  // p + R * B_i, the spherical joint
    double length_m = 0.0;
    /// 0 fully retracted (stroke_min), 1 fully extended (stroke_max); outside [0, 1] beyond a stop.
    double stroke_fraction = 0.0;
};

struct PlatformFrame {
    Eigen::Vector3d angles_deg = Eigen::Vector3d::Zero();
    Eigen::Matrix3d rotation = Eigen::Matrix3d::Identity();
    Eigen::Vector3d pivot_m = Eigen::Vector3d::Zero();
    std::array<LegFrame, 3> legs{};
    kinematics::PoseCheck check;
    /// False for NaN or infinite angles: then only `check` is meaningful (it says kNotFinite).
    bool finite = true;
};

PlatformFrame platform_frame(const kinematics::Mechanism& mechanism, const Eigen::Vector3d& angles_deg);

/// How close a leg is to either end of its stroke, 0 at a stop and 0.5 in the middle; negative beyond one.
double stroke_margin(double stroke_fraction);

}  // namespace talus::ui
