#pragma once
// Every sample of a plan checked against the device and the patient; a plan that fails is never run.
// Limits: the stroke and the joint limits (kinematics::check_pose), the actuator speed
// (profile.max_actuator_speed_m_s) both at each sample (J(q) q') and from each sample to the next (what the
// device's safety limiter checks between setpoints, with its allowance), a margin from singular poses
// (condition number of the orientation Jacobian), the profile's clinical range and the patient's pain-free
// range (which narrows the others). Wherever the limiter could be stricter (the pose it solves by forward
// kinematics, the run clock's rounding), the validator is a hair stricter still: a plan called valid is
// never refused by the limiter (docs/plan-limits.md).
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "talus/kinematics/device_profile.hpp"
#include "talus/kinematics/mechanism.hpp"
#include "talus/sessions/session_plan.hpp"
#include "talus/sessions/trajectory.hpp"

namespace talus::sessions {

enum class Limit {
    kNotFinite,
    kStrokeMin,
    kStrokeMax,
    kUniversalJoint,
    kSphericalJoint,
    kActuatorSpeed,
    kConditionNumber,
    kClinicalRange,
    kPatientRange,
};
/// "not_finite", "stroke_min", "stroke_max", "universal_joint", "spherical_joint", "actuator_speed",
/// "condition_number", "clinical_range", "patient_range" (stable names used in JSON output).
std::string_view limit_name(Limit limit);

/// The nearest setting of the plan that removes the violation, e.g. field "exercises[1].to_deg",
/// current 25, suggested 20. A composer can apply it as one undoable edit.
struct Suggestion {
    std::string field;  // JSON path in the plan file
    double current = 0.0;
    double suggested = 0.0;
    std::string text;  // "reduce to_deg from 25 to 20 (the patient's pain-free dorsiflexion)"
};

/// One run of consecutive samples that break the same limit in the same repetition of an exercise.
struct Violation {
    Limit limit = Limit::kNotFinite;
    int exercise_index = 0;
    int repetition = -1;  // -1: in a glide or a rest
    SamplePhase phase = SamplePhase::kGlide;
    int leg = -1;   // 0-based, for stroke, joint and speed limits
    int axis = -1;  // kinematics::Axis (psi, theta, phi), for range limits
    double start_s = 0.0;
    double end_s = 0.0;
    double value = 0.0;  // the worst over the run: metres, degrees, m/s or a plain number
    double bound = 0.0;
    std::string unit;  // "m", "deg", "m/s", ""
    /// Actuator speed only: the worst value is a leg's displacement from one sample to the next times the
    /// rate (what the device's safety limiter checks), not its speed at a sample.
    bool between_samples = false;
    std::optional<Suggestion> suggestion;
    std::string message;  // one sentence naming all of the above
};

struct ValidationReport {
    std::vector<Violation> violations;
    std::size_t samples_checked = 0;
    double duration_s = 0.0;
    bool valid() const { return violations.empty(); }
};

inline constexpr double kDefaultConditionBound = 50.0;

struct ValidationOptions {
    /// The patient's pain-free range (their latest assessment); narrows the profile's clinical range.
    std::optional<kinematics::RangeOfMotion> patient_range;
    /// Poses whose orientation-Jacobian condition number exceeds this are too close to a singular pose.
    /// Never looser than the limiter's forward kinematics accepts (1e6 in the 1-norm, 1e6 / 3 here).
    double condition_bound = kDefaultConditionBound;
};

/// The limits a plan is checked against: the profile's clinical range narrowed by the patient's range.
kinematics::RangeOfMotion allowed_range(const kinematics::DeviceProfile& profile,
                                        const ValidationOptions& options);

/// Checks the samples of an expanded plan (the plan is needed to name fields in suggestions). Throws
/// kinematics::ProfileError when the mechanism has no actuator speed limit (a hand-built profile): no
/// plan is called valid unchecked for speed.
ValidationReport validate_trajectory(const SessionPlan& plan, const Trajectory& trajectory,
                                     const kinematics::DeviceProfile& profile,
                                     const kinematics::Mechanism& mechanism,
                                     const ValidationOptions& options = {});
/// Expands and checks; throws PlanError for a plan that cannot be expanded.
ValidationReport validate_plan(const SessionPlan& plan, const kinematics::DeviceProfile& profile,
                               const ValidationOptions& options = {});

/// {"valid": false, "samples_checked": N, "duration_s": T, "violations": [{...}, ...]}
std::string validation_report_to_json(const ValidationReport& report);

}  // namespace talus::sessions
