#pragma once
// Every sample of a plan checked against the device and the patient; a plan that fails is never run.
// Limits: the stroke and the joint limits (kinematics::check_pose), the actuator speed
// (profile.max_actuator_speed_m_s) both at each sample (J(q) q') and from each sample to the next (what the
// device's safety limiter checks between setpoints, with its allowance), a margin from singular poses
// (condition number of the orientation Jacobian), the actuators' force rating under a session's loads, the
// ankle's axis moving from its neutral place (a clinical limit, ankle_axis_shift.hpp), the profile's clinical
// range and the patient's pain-free range (which narrows the others). Wherever the limiter could be stricter
// (the pose it solves by forward kinematics, the run clock's rounding), the validator is a hair stricter
// still: a plan called valid is never refused by the limiter (docs/plan-limits.md).
//
// The checker is here (src/plan_validation.cpp, with the pose limits of src/pose_limits); what it finds is
// violation.hpp, the suggested fixes src/plan_suggestions, their English violation_wording.hpp and the
// CLI's JSON validation_report_json.hpp.
#include <optional>

#include "talus/kinematics/device_profile.hpp"
#include "talus/kinematics/mechanism.hpp"
#include "talus/sessions/session_plan.hpp"
#include "talus/sessions/trajectory.hpp"
#include "talus/sessions/violation.hpp"

namespace talus::sessions {

inline constexpr double kDefaultConditionBound = 50.0;

struct ValidationOptions {
    /// The patient's pain-free range (their latest assessment); narrows the profile's clinical range.
    std::optional<kinematics::RangeOfMotion> patient_range;
    /// The patient's own height of the ankle's axis above the foot plate, metres; overrides the profile's
    /// (kinematics::Mechanism::ankle_axis_height_m) for the ankle shift limit.
    std::optional<double> ankle_axis_height_m;
    /// Poses whose orientation-Jacobian condition number exceeds this are too close to a singular pose.
    /// Never looser than the limiter's forward kinematics accepts (1e6 in the 1-norm, 1e6 / 3 here).
    double condition_bound = kDefaultConditionBound;
};

/// The limits a plan is checked against: the profile's clinical range narrowed by the patient's range.
kinematics::RangeOfMotion allowed_range(const kinematics::DeviceProfile& profile,
                                        const ValidationOptions& options);

/// Checks the samples of an expanded plan (the plan is needed to name fields in suggestions): the mechanism's
/// limits on the platform's angles, the clinical and the patient's range on the foot's (trajectory.side).
/// Throws
/// kinematics::ProfileError when the mechanism has no actuator speed limit (a hand-built profile): no
/// plan is called valid unchecked for speed.
ValidationReport validate_trajectory(const SessionPlan& plan, const Trajectory& trajectory,
                                     const kinematics::DeviceProfile& profile,
                                     const kinematics::Mechanism& mechanism,
                                     const ValidationOptions& options = {});
/// Expands for the foot on the platform and checks; throws PlanError for a plan that cannot be expanded. A
/// plan valid for one foot may not be for the other: the platform is not mirror-symmetric.
ValidationReport validate_plan(const SessionPlan& plan, const kinematics::DeviceProfile& profile,
                               kinematics::FootSide side, const ValidationOptions& options = {});

}  // namespace talus::sessions
