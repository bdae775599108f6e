#include "talus/sessions/run_summary.hpp"

#include <algorithm>
#include <vector>

#include "talus/kinematics/pose.hpp"

namespace talus::sessions {

namespace {

/// Every angle an exercise rests at on one axis (its end points), neutral included: a session starts and
/// ends there.
std::vector<double> resting_angles_deg(const Exercise& exercise, int axis) {
    std::vector<double> angles{0.0};
    if (movement_axis(exercise.movement) == axis) {
        angles.push_back(exercise.from_deg);
        angles.push_back(exercise.to_deg);
    } else if (exercise.movement == Movement::kCircumduction) {
        if (axis == kinematics::kTheta) {
            angles.push_back(exercise.dorsiflexion_range.from_deg);
            angles.push_back(exercise.dorsiflexion_range.to_deg);
        } else if (axis == kinematics::kPhi) {
            angles.push_back(exercise.eversion_range.from_deg);
            angles.push_back(exercise.eversion_range.to_deg);
        }
    } else if (exercise.movement == Movement::kKeyframes) {
        for (const Keyframe& keyframe : exercise.keyframes) {
            angles.push_back(axis == kinematics::kPsi     ? keyframe.psi_deg
                             : axis == kinematics::kTheta ? keyframe.theta_deg
                                                          : keyframe.phi_deg);
        }
    }
    return angles;
}

/// How far `range` goes into the direction `sign`, when it goes there at all.
std::optional<double> extent_deg(const kinematics::AngleRange& range, int sign) {
    const double extent = sign > 0 ? range.max_deg : -range.min_deg;
    return extent >= kExercisedDeg ? std::optional<double>(extent) : std::nullopt;
}

std::optional<RomAssessment> assessment_in_force(const PatientProgress& progress,
                                                 const std::string& started_at) {
    std::optional<RomAssessment> in_force;
    for (const RomAssessment& assessment : progress.assessments) {  // oldest first
        if (assessment.assessed_at <= started_at) {  // both ISO 8601 UTC: text order is time order
            in_force = assessment;
        }
    }
    return in_force;
}

}  // namespace

std::optional<double> planned_extent_deg(const SessionPlan& plan, int axis, int sign) {
    double furthest = 0.0;
    for (const Exercise& exercise : plan.exercises) {
        for (const double angle : resting_angles_deg(exercise, axis)) {
            furthest = std::max(furthest, sign * angle);
        }
    }
    return furthest >= kExercisedDeg ? std::optional<double>(furthest) : std::nullopt;
}

RunSummary summarize_run(const SessionPlan& plan, std::int64_t run_id, const std::string& started_at,
                         const PatientProgress& progress) {
    RunSummary summary;
    summary.run_id = run_id;
    summary.assessment_in_force = assessment_in_force(progress, started_at);
    summary.pain_stop_rule = progress.pain_stop_rule;
    const AchievedRange* reached = nullptr;
    for (std::size_t i = 0; i < progress.runs.size(); ++i) {
        if (progress.runs[i].run_id == run_id) {
            reached = &progress.runs[i];
            if (i < progress.pain.size()) {
                summary.pain = progress.pain[i];
            }
        }
    }
    summary.reached_from_measured = reached != nullptr && reached->measured;
    std::size_t index = 0;
    for (const int axis : {kinematics::kTheta, kinematics::kPhi, kinematics::kPsi}) {
        for (const int sign : {1, -1}) {
            DirectionSummary& direction = summary.directions[index++];
            direction.axis = axis;
            direction.sign = sign;
            direction.planned_deg = planned_extent_deg(plan, axis, sign);
            if (reached != nullptr) {
                direction.reached_deg = extent_deg(reached->range.axis(axis), sign);
            }
            if (summary.assessment_in_force) {
                const kinematics::AngleRange& limit = summary.assessment_in_force->pain_free.axis(axis);
                const double extent = sign > 0 ? limit.max_deg : -limit.min_deg;
                direction.pain_free_deg = std::max(extent, 0.0);
            }
        }
    }
    for (const PainEvent& event : summary.pain.events) {
        if (event.rating && pain_reaches_stop_rule(*event.rating, summary.pain_stop_rule)) {
            ++summary.pain_stops;
        }
    }
    return summary;
}

}  // namespace talus::sessions
