#pragma once
// The worst leg force a load case asks of the actuators, over a grid of poses: the support load over the
// clinical range and the whole foot plate, and the mobilising torque along each direction of motion.
// Statics by solve_statics' map (statics.hpp); the load cases and their sources: load_cases.hpp and
// docs/statics.md.
#include <cstdint>
#include <optional>
#include <vector>

#include <Eigen/Core>

#include "talus/kinematics/device_profile.hpp"
#include "talus/kinematics/load_cases.hpp"
#include "talus/kinematics/mechanism.hpp"

namespace talus::kinematics {

struct WorstLegForce {
    /// max_i |f_i| over every pose solved (zero when none was).
    double max_abs_leg_force_n = 0.0;
    Eigen::Vector3d pose_deg = Eigen::Vector3d::Zero();  // psi, theta, phi where it was found
    int leg = -1;                                        // 0..2
    double leg_force_n = 0.0;                            // signed: positive pushes
    /// The support load's point on the plate (platform frame); unused for mobilisation.
    PlatformPoint load_point_m{};
    std::int64_t poses_checked = 0;
    /// Poses refused as singular: no finite forces hold the platform there, whatever the rating.
    std::int64_t singular_poses = 0;
    std::optional<Eigen::Vector3d> first_singular_deg;
    bool all_solved() const { return singular_poses == 0; }
};

/// The support load (load_cases.support_load_n) pointing down in the base frame at every corner of the foot
/// plate, with the platform's weight, at every pose of the range on a grid of step_deg (corners of the box
/// included). The corners are the whole plate: at one pose each leg force is an affine function of the
/// load point, so its extremes over a rectangle are at the corners. Down, not along the plate's normal: the
/// load is the leg's weight and push, which the shank sets and which does not turn with the platform
/// (docs/statics.md).
WorstLegForce worst_support_leg_force(const Mechanism& mechanism, const RangeOfMotion& range,
                                      const LoadCases& cases, double step_deg);

/// The support load's worst leg force along one axis (0 psi, 1 theta, 2 phi): at each value of that axis
/// on the range's step_deg grid, worst_support_leg_force over the rest of the range with the axis held
/// there. The largest of them is worst_support_leg_force over the whole range (the Workspace screen plots
/// them per axis).
struct AxisSliceForce {
    double angle_deg = 0.0;  // the platform's angle on the axis
    WorstLegForce worst;
};
std::vector<AxisSliceForce> support_leg_force_along_axis(const Mechanism& mechanism,
                                                         const RangeOfMotion& range, const LoadCases& cases,
                                                         int axis, double step_deg);

/// Turning the ankle along one direction of motion (axis 0 psi, 1 theta, 2 phi; direction +1 or -1) from
/// neutral to the end of the range, the other angles at zero, every step_deg: the ankle resists with a
/// couple of load_cases.mobilisation_torque_n_m against the motion, and the platform and the foot weigh on
/// the platform at their centres of mass.
WorstLegForce worst_mobilisation_leg_force(const Mechanism& mechanism, const RangeOfMotion& range,
                                           const LoadCases& cases, int axis, int direction, double step_deg);

}  // namespace talus::kinematics
