#pragma once
// One session at a glance, for its report and the Replay screen: for each clinical direction how far the
// plan meant to go, how far the run went and the pain-free limit that was in force when it started; and the
// pain recorded with it (before, after, each press of the Pain button, and which of them reached the
// patient's stop rule). All in the foot's clinical angles, whichever foot was on the platform.
#include <array>
#include <cstdint>
#include <optional>
#include <string>

#include "talus/sessions/patient_progress.hpp"
#include "talus/sessions/session_plan.hpp"

namespace talus::sessions {

/// Less than this far into a direction is not having exercised it: a run or a plan that never went half a
/// degree into plantarflexion has no "reached" or "planned" plantarflexion, rather than a 0° that reads as
/// a foot that could not move.
inline constexpr double kExercisedDeg = 0.5;

/// One direction of one axis: the positive one (dorsiflexion, eversion, abduction) or the negative one.
/// Every angle is how far into that direction, in degrees (never negative).
struct DirectionSummary {
    int axis = 0;                         // kinematics::Axis
    int sign = 1;                         // +1 the positive direction, -1 the negative one
    std::optional<double> planned_deg;    // none: the plan never goes that way
    std::optional<double> reached_deg;    // none: the run did not go that way
    std::optional<double> pain_free_deg;  // none: no assessment was in force
};

struct RunSummary {
    std::int64_t run_id = 0;
    /// Dorsiflexion, plantarflexion, eversion, inversion, abduction, adduction.
    std::array<DirectionSummary, 6> directions{};
    /// The reached angles are the measured pose's (the device reported it) rather than the commanded one.
    bool reached_from_measured = false;
    /// The latest assessment at or before the run's start: the one its plan was checked against.
    std::optional<RomAssessment> assessment_in_force;
    RunPain pain;
    /// The patient's stop rule now (the store keeps the current rule, not its history).
    std::optional<int> pain_stop_rule;
    /// Pain button presses whose rating reached that rule.
    int pain_stops = 0;
};

/// The furthest `plan` goes into one direction (axis, sign), from its exercises' end points (every motion
/// profile rests at both ends and never overshoots them); none when it never goes that way.
std::optional<double> planned_extent_deg(const SessionPlan& plan, int axis, int sign);

/// `run_id` of `progress`'s patient, played from `plan`. A run that progress does not list (a jog, or one
/// with no samples) has no reached angles and no pain.
RunSummary summarize_run(const SessionPlan& plan, std::int64_t run_id, const std::string& started_at,
                         const PatientProgress& progress);

}  // namespace talus::sessions
