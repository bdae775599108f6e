#include "talus/kinematics/pose_check.hpp"

#include <iomanip>
#include <sstream>

#include "reachability.hpp"
#include "talus/kinematics/angles.hpp"
#include "talus/kinematics/enum_names.hpp"
#include "talus/kinematics/inverse_kinematics_geometric.hpp"
#include "talus/kinematics/joint_angles.hpp"
#include "talus/kinematics/rotation.hpp"

namespace talus::kinematics {
namespace {

void check_joint_limit(const Eigen::Vector3d& angles_rad, const std::optional<double>& limit_rad,
                       PoseLimit limit, std::vector<PoseViolation>& violations) {
    if (!limit_rad) {
        return;
    }
    for (int leg = 0; leg < 3; ++leg) {
        if (angles_rad[leg] > *limit_rad) {
            violations.push_back({limit, leg, degrees(angles_rad[leg]), degrees(*limit_rad)});
        }
    }
}

}  // namespace

PoseCheck check_pose(const Mechanism& mechanism, const Pose& pose) {
    PoseCheck check;
    if (!pose.is_finite()) {
        check.lengths_m.setConstant(std::numeric_limits<double>::quiet_NaN());
        check.violations.push_back({PoseLimit::kNotFinite, -1, 0.0, 0.0});
        return check;
    }
    check.lengths_m = inverse_kinematics_geometric(mechanism, pose);
    for (int leg = 0; leg < 3; ++leg) {
        const double length = check.lengths_m[leg];
        if (length < mechanism.stroke_min_m) {
            check.violations.push_back({PoseLimit::kStrokeMin, leg, length, mechanism.stroke_min_m});
        } else if (length > mechanism.stroke_max_m) {
            check.violations.push_back({PoseLimit::kStrokeMax, leg, length, mechanism.stroke_max_m});
        }
    }
    check_joint_limit(universal_joint_angles(mechanism, pose), mechanism.universal_joint_max_rad,
                      PoseLimit::kUniversalJoint, check.violations);
    check_joint_limit(spherical_joint_angles(mechanism, pose), mechanism.spherical_joint_max_rad,
                      PoseLimit::kSphericalJoint, check.violations);
    return check;
}

bool is_pose_reachable(const Mechanism& mechanism, const Pose& pose) {
    if (!pose.is_finite()) {
        return false;
    }
    return detail::reachable(mechanism, detail::StrokeLimits(mechanism), rotation_matrix(pose.angles_rad),
                             pose.position_m);
}

std::string limit_name(PoseLimit limit) {
    static constexpr EnumNames<PoseLimit, 5> kLimitNames{{{
        {PoseLimit::kNotFinite, "not_finite"},
        {PoseLimit::kStrokeMin, "stroke_min"},
        {PoseLimit::kStrokeMax, "stroke_max"},
        {PoseLimit::kUniversalJoint, "universal_joint"},
        {PoseLimit::kSphericalJoint, "spherical_joint"},
    }}};
    return std::string(kLimitNames.name(limit));
}

std::string describe(const PoseViolation& violation) {
    std::ostringstream text;
    text << std::fixed;
    const int leg = violation.leg + 1;
    switch (violation.limit) {
        case PoseLimit::kNotFinite:
            return "the pose has a coordinate that is not a finite number";
        case PoseLimit::kStrokeMin:
            text << std::setprecision(4) << "actuator " << leg << " would be " << violation.value
                 << " m, shorter than its stroke minimum " << violation.bound << " m";
            break;
        case PoseLimit::kStrokeMax:
            text << std::setprecision(4) << "actuator " << leg << " would be " << violation.value
                 << " m, longer than its stroke maximum " << violation.bound << " m";
            break;
        case PoseLimit::kUniversalJoint:
            text << std::setprecision(1) << "base joint " << leg << " would bend " << violation.value
                 << " deg, beyond its limit " << violation.bound << " deg";
            break;
        case PoseLimit::kSphericalJoint:
            text << std::setprecision(1) << "platform joint " << leg << " would bend " << violation.value
                 << " deg, beyond its limit " << violation.bound << " deg";
            break;
    }
    return text.str();
}

}  // namespace talus::kinematics
