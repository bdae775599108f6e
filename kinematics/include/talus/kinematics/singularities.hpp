#pragma once
// Singularities, as the paper does them and as it does not.
//
// The paper (section IV.B.3) sets det J = 0 and tries every angle set in {0, 90, 180, 270}^3 degrees for each
// decoupled Jacobian, then merges sets that are the same orientation. singular_angle_sets() repeats that
// numerically at the pivot. singularity_margin() answers what the paper does not: how far the clinical range
// is from the nearest singular or ill-conditioned pose.
#include <vector>

#include <Eigen/Core>

#include "talus/kinematics/device_profile.hpp"
#include "talus/kinematics/mechanism.hpp"
#include "talus/kinematics/pose.hpp"

namespace talus::kinematics {

struct AngleSetSingularity {
    Eigen::Vector3d angles_deg;  // psi, theta, phi
    double position_determinant = 0.0;
    double orientation_determinant = 0.0;
    bool position_singular = false;
    bool orientation_singular = false;
    /// Singular for the angular-velocity Jacobian: the mechanism itself, not the Euler angles, loses control.
    double angular_velocity_determinant = 0.0;
    bool mechanism_singular = false;
    int orientation_group = -1;  // sets with the same index give the same rotation matrix
};

struct AngleSetAnalysis {
    std::vector<AngleSetSingularity> sets;  // all 64
    int orientation_groups = 0;             // distinct rotations among the 64 sets (24 are possible)
    int position_singular_sets = 0;
    int position_singular_groups = 0;
    int orientation_singular_sets = 0;
    int orientation_singular_groups = 0;
    int mechanism_singular_sets = 0;
    int mechanism_singular_groups = 0;
};

/// A Jacobian whose condition number exceeds singular_condition (or is infinite) counts as singular: the
/// determinant alone depends on the units and the size of the mechanism, its ratio to the scale does not.
AngleSetAnalysis singular_angle_sets(const Mechanism& mechanism, double singular_condition = 1e8);

/// Condition numbers here are of the angular-velocity Jacobian (jacobian.hpp), so that gimbal lock of the
/// Euler angles at theta = +-90 degrees is not mistaken for a singular mechanism.
struct SingularityMargin {
    double condition_bound = 0.0;
    double grid_step_deg = 0.0;
    /// The worst condition number inside the clinical range, and where.
    double worst_condition_in_range = 0.0;
    Eigen::Vector3d worst_pose_deg = Eigen::Vector3d::Zero();
    /// The nearest pose (Euclidean distance in degrees from the clinical box) whose condition number
    /// exceeds condition_bound; 0 when one lies inside the range. Infinite when none was found on the grid.
    double distance_to_ill_conditioned_deg = 0.0;
    Eigen::Vector3d nearest_ill_conditioned_deg = Eigen::Vector3d::Zero();
    /// The same for a singular pose (condition number above 1e8, |det| numerically zero).
    double distance_to_singular_deg = 0.0;
    Eigen::Vector3d nearest_singular_deg = Eigen::Vector3d::Zero();
    /// Largest leg-length change when psi alone moves 1 degree from neutral: near zero means the neutral
    /// pose cannot sense or drive abduction/adduction to first order.
    double neutral_abduction_sensitivity_m_per_deg = 0.0;
};

SingularityMargin singularity_margin(const Mechanism& mechanism, const RangeOfMotion& range,
                                     double condition_bound = 50.0, double grid_step_deg = 1.0);

}  // namespace talus::kinematics
