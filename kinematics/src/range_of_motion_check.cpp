#include "talus/kinematics/range_of_motion_check.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "talus/kinematics/device_pose.hpp"
#include "talus/kinematics/range_grid.hpp"

namespace talus::kinematics {
namespace {

double stroke_spare_m(const Mechanism& mechanism, const LegLengths& lengths) {
    return std::min((lengths.array() - mechanism.stroke_min_m).minCoeff(),
                    (mechanism.stroke_max_m - lengths.array()).minCoeff());
}

}  // namespace

RangeOfMotionReport check_range_of_motion(const Mechanism& mechanism, const RangeOfMotion& range,
                                          double grid_step_deg) {
    RangeOfMotionReport report;
    report.range = range;
    report.grid_step_deg = grid_step_deg;
    report.min_stroke_spare_m = std::numeric_limits<double>::infinity();
    report.min_length_m = std::numeric_limits<double>::infinity();
    report.max_length_m = -std::numeric_limits<double>::infinity();
    report.axis_alone_covered = {true, true, true};
    for_each_pose_in(range, grid_step_deg, [&](const Eigen::Vector3d& pose_deg) {
        const PoseCheck check = check_pose(
            mechanism, device_pose(mechanism, angles_from_degrees(pose_deg[0], pose_deg[1], pose_deg[2])));
        ++report.poses_checked;
        report.min_length_m = std::min(report.min_length_m, check.lengths_m.minCoeff());
        report.max_length_m = std::max(report.max_length_m, check.lengths_m.maxCoeff());
        const double spare = stroke_spare_m(mechanism, check.lengths_m);
        if (spare < report.min_stroke_spare_m) {
            report.min_stroke_spare_m = spare;
            report.tightest_pose_deg = pose_deg;
        }
        if (check.valid()) {
            return;
        }
        ++report.poses_unreachable;
        if (!report.first_unreachable_deg) {
            report.first_unreachable_deg = pose_deg;
            report.first_unreachable_violations = check.violations;
        }
    });
    // Each movement alone (the others at zero, whether or not the grid passes through zero).
    for (int axis = 0; axis < 3; ++axis) {
        for (double value : range.axis(axis).samples(grid_step_deg)) {
            Eigen::Vector3d pose_deg = Eigen::Vector3d::Zero();
            pose_deg[axis] = value;
            const Pose pose =
                device_pose(mechanism, angles_from_degrees(pose_deg[0], pose_deg[1], pose_deg[2]));
            if (!check_pose(mechanism, pose).valid()) {
                report.axis_alone_covered[axis] = false;
            }
        }
    }
    return report;
}

}  // namespace talus::kinematics
