#pragma once
// One pose against the limits plan validation applies to every sample, speed apart (a pose on its own has
// none): the mechanism's stroke and joints (kinematics::check_pose), the margin from singular poses (the
// orientation Jacobian's condition number against the validator's bound), the profile's clinical range and
// the patient's pain-free range. A preview that calls a pose "Reachable" says what validation would say of
// it, not only that the legs can get there.
#include <optional>
#include <vector>

#include "talus/kinematics/device_profile.hpp"
#include "talus/kinematics/foot_side.hpp"
#include "talus/kinematics/mechanism.hpp"
#include "talus/kinematics/pose.hpp"
#include "talus/kinematics/pose_check.hpp"
#include "talus/sessions/plan_validation.hpp"

namespace talus::clinic {

/// The limits beyond the mechanism's own: what the clinic's profile and patient allow.
struct PoseLimits {
    kinematics::RangeOfMotion clinical_range = kinematics::paper_clinical_range();
    /// The patient's latest pain-free range; none when no patient or no assessment.
    std::optional<kinematics::RangeOfMotion> pain_free;
    double condition_bound = sessions::kDefaultConditionBound;
    bool operator==(const PoseLimits&) const = default;
};

/// One axis outside a range.
struct RangeBreach {
    int axis = 0;  // kinematics::Axis
    double value_deg = 0.0;
    /// The range that binds on that axis (sessions::axis_bounds: the tighter bound on each side).
    kinematics::AngleRange range;
    /// True when the bound crossed is the patient's pain-free one, false when it is the clinical range's.
    bool pain_free = false;
};

struct PoseVerdict {
    kinematics::PoseCheck mechanism;
    /// Set when the condition number is beyond the bound: too close to a singular pose.
    std::optional<double> condition_number;
    double condition_bound = sessions::kDefaultConditionBound;
    std::vector<RangeBreach> ranges;

    bool reachable() const { return mechanism.valid(); }
    /// Reachable and inside every limit: what validation would accept.
    bool allowed() const { return mechanism.valid() && !condition_number && ranges.empty(); }
};

/// angles_rad: the platform's (the pose as drawn), not the foot's; `side` is the foot on the platform,
/// whose clinical angles the ranges are judged in.
PoseVerdict judge_pose(const kinematics::Mechanism& mechanism, const PoseLimits& limits,
                       kinematics::FootSide side, const kinematics::Angles& angles_rad);

/// Every plan starts and ends at neutral (its glides join neutral, the exercises and neutral again): when
/// neutral is not allowed, no plan can run under these limits, whatever is composed (the paper's layout,
/// singular at neutral). The verdict at neutral, to say why.
PoseVerdict judge_neutral(const kinematics::Mechanism& mechanism, const PoseLimits& limits);

}  // namespace talus::clinic
