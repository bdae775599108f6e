#pragma once
// Whether the mechanism can take a pose: every leg inside its stroke and, when the profile sets them,
// every joint inside its limit. Used by the workspace sweeps, the CLI and, through sessions/, every sample
// of a plan.
#include <string>
#include <vector>

#include "talus/kinematics/mechanism.hpp"
#include "talus/kinematics/pose.hpp"

namespace talus::kinematics {

enum class PoseLimit { kNotFinite, kStrokeMin, kStrokeMax, kUniversalJoint, kSphericalJoint };

struct PoseViolation {
    PoseLimit limit;
    int leg = -1;        // 0-based; -1 when the pose as a whole is at fault
    double value = 0.0;  // metres for strokes, degrees for joints
    double bound = 0.0;
};

struct PoseCheck {
    LegLengths lengths_m = LegLengths::Zero();
    std::vector<PoseViolation> violations;
    bool valid() const { return violations.empty(); }
};

PoseCheck check_pose(const Mechanism& mechanism, const Pose& pose);
/// The same verdict as check_pose(...).valid() without building the report: for sweeps.
bool is_pose_reachable(const Mechanism& mechanism, const Pose& pose);
/// "stroke_max", "universal_joint", ... (stable names used in JSON output).
std::string limit_name(PoseLimit limit);
/// "leg 2 length 0.2712 m above the stroke maximum 0.2650 m"
std::string describe(const PoseViolation& violation);

}  // namespace talus::kinematics
