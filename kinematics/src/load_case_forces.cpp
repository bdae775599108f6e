#include "talus/kinematics/load_case_forces.hpp"

#include <cmath>

#include "talus/kinematics/angles.hpp"
#include "talus/kinematics/carried_weights.hpp"
#include "talus/kinematics/range_grid.hpp"
#include "talus/kinematics/statics.hpp"

namespace talus::kinematics {
namespace {

/// Keeps the largest |f_i|; records a singular pose instead when the map was refused.
class WorstTracker {
  public:
    explicit WorstTracker(WorstLegForce& worst) : worst_(worst) {}
    bool count_pose(const StaticsMap& map, const Eigen::Vector3d& pose_deg) {
        ++worst_.poses_checked;
        if (!map.refusal) {
            return true;
        }
        ++worst_.singular_poses;
        if (!worst_.first_singular_deg) {
            worst_.first_singular_deg = pose_deg;
        }
        return false;
    }
    /// True when this balance is the new worst.
    bool offer(const StaticBalance& balance, const Eigen::Vector3d& pose_deg) {
        Eigen::Index leg = 0;
        const double largest = balance.leg_forces_n.cwiseAbs().maxCoeff(&leg);
        if (largest <= worst_.max_abs_leg_force_n && worst_.leg >= 0) {
            return false;
        }
        worst_.max_abs_leg_force_n = largest;
        worst_.leg = static_cast<int>(leg);
        worst_.leg_force_n = balance.leg_forces_n[leg];
        worst_.pose_deg = pose_deg;
        return true;
    }

  private:
    WorstLegForce& worst_;
};

/// Two loads on one platform: forces add, and so do their moments about the pivot.
StaticBalance sum(const StaticBalance& a, const StaticBalance& b) {
    return {a.leg_forces_n + b.leg_forces_n, a.pivot_force_n + b.pivot_force_n};
}

}  // namespace

WorstLegForce worst_support_leg_force(const Mechanism& mechanism, const RangeOfMotion& range,
                                      const LoadCases& cases, double step_deg) {
    WorstLegForce worst;
    WorstTracker tracker(worst);
    const auto corners = cases.foot_plate.corners();
    for_each_pose_in(range, step_deg, [&](const Eigen::Vector3d& pose_deg) {
        const StaticsMap map =
            statics_map(mechanism, angles_from_degrees(pose_deg[0], pose_deg[1], pose_deg[2]));
        if (!tracker.count_pose(map, pose_deg)) {
            return;
        }
        const StaticBalance weight = map.balance(platform_weight_load(cases));
        for (const PlatformPoint& corner : corners) {
            const PlatformLoad support{cases.support_load_n * downwards(), platform_point(corner),
                                       Eigen::Vector3d::Zero()};
            if (tracker.offer(sum(weight, map.balance(support)), pose_deg)) {
                worst.load_point_m = corner;
            }
        }
    });
    return worst;
}

std::vector<AxisSliceForce> support_leg_force_along_axis(const Mechanism& mechanism,
                                                         const RangeOfMotion& range, const LoadCases& cases,
                                                         int axis, double step_deg) {
    std::vector<AxisSliceForce> slices;
    for (const double angle_deg : range.axis(axis).samples(step_deg)) {
        RangeOfMotion slice = range;
        AngleRange& held = axis == kPsi     ? slice.abduction
                           : axis == kTheta ? slice.dorsiflexion
                                            : slice.eversion;
        held = {angle_deg, angle_deg};
        slices.push_back({angle_deg, worst_support_leg_force(mechanism, slice, cases, step_deg)});
    }
    return slices;
}

WorstLegForce worst_mobilisation_leg_force(const Mechanism& mechanism, const RangeOfMotion& range,
                                           const LoadCases& cases, int axis, int direction, double step_deg) {
    WorstLegForce worst;
    WorstTracker tracker(worst);
    const AngleRange& span = range.axis(axis);
    const double end_deg = direction > 0 ? span.max_deg : span.min_deg;
    // Along this direction only: from neutral (or the range's nearer end, if neutral is outside it) to the
    // end, both included.
    const double start_deg = span.contains(0.0) ? 0.0 : (direction > 0 ? span.min_deg : span.max_deg);
    const double length_deg = std::abs(end_deg - start_deg);
    const int steps = length_deg > 0.0 ? static_cast<int>(std::ceil(length_deg / step_deg)) : 0;
    // In the base frame: with the other two angles at zero, the platform turns about base axis `axis`
    // (R = Rz(psi) Ry(theta) Rx(phi) reduces to one rotation about z, y or x).
    Eigen::Vector3d axis_unit = Eigen::Vector3d::Zero();
    axis_unit[2 - axis] = 1.0;
    const PlatformLoad foot = foot_weight_load(cases);
    for (int s = 0; s <= steps; ++s) {
        Eigen::Vector3d pose_deg = Eigen::Vector3d::Zero();
        pose_deg[axis] = steps == 0 ? start_deg : start_deg + (end_deg - start_deg) * s / steps;
        const StaticsMap map =
            statics_map(mechanism, angles_from_degrees(pose_deg[0], pose_deg[1], pose_deg[2]));
        if (!tracker.count_pose(map, pose_deg)) {
            continue;
        }
        // The ankle resists the motion: a couple on the platform against `direction`.
        const double torque_n_m = cases.mobilisation_torque_n_m(axis, radians(pose_deg[axis]));
        const PlatformLoad resistance{Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero(),
                                      -direction * torque_n_m * axis_unit};
        tracker.offer(
            sum(sum(map.balance(platform_weight_load(cases)), map.balance(foot)), map.balance(resistance)),
            pose_deg);
    }
    return worst;
}

}  // namespace talus::kinematics
