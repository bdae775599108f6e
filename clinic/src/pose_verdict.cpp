#include "talus/clinic/pose_verdict.hpp"

#include <cmath>
#include <numbers>

#include "talus/kinematics/device_pose.hpp"
#include "talus/kinematics/jacobian.hpp"
#include "talus/sessions/range_limits.hpp"

namespace talus::clinic {

PoseVerdict judge_pose(const kinematics::Mechanism& mechanism, const PoseLimits& limits,
                       kinematics::FootSide side, const kinematics::Angles& angles_rad) {
    PoseVerdict verdict;
    verdict.condition_bound = limits.condition_bound;
    const kinematics::Pose pose = kinematics::device_pose(mechanism, angles_rad);
    verdict.mechanism = kinematics::check_pose(mechanism, pose);
    if (!pose.is_finite()) {
        return verdict;  // check_pose says so; nothing else can be measured
    }
    const double condition =
        kinematics::conditioning(kinematics::orientation_jacobian(mechanism, pose)).condition_number;
    if (!(condition <= limits.condition_bound)) {
        verdict.condition_number = condition;
    }
    // The ranges are the foot's: the platform's angles mirrored back.
    const kinematics::Angles clinical_rad = kinematics::clinical_angles(angles_rad, side);
    for (int axis = 0; axis < 3; ++axis) {
        const double value_deg = clinical_rad[axis] * 180.0 / std::numbers::pi;
        const sessions::AxisBounds bounds =
            sessions::axis_bounds(axis, limits.clinical_range, limits.pain_free);
        if (bounds.above(value_deg) || bounds.below(value_deg)) {
            const bool pain_free =
                bounds.above(value_deg) ? bounds.max_is_pain_free : bounds.min_is_pain_free;
            verdict.ranges.push_back({axis, value_deg, bounds.range, pain_free});
        }
    }
    return verdict;
}

PoseVerdict judge_neutral(const kinematics::Mechanism& mechanism, const PoseLimits& limits) {
    // Neutral is neutral for either foot.
    return judge_pose(mechanism, limits, kinematics::FootSide::kRight, kinematics::Angles::Zero());
}

}  // namespace talus::clinic
