#pragma once
// A run: one plan played on the device for one patient, with frozen copies of the plan and the device
// profile as they were, so that it can be replayed and audited whatever is edited later.
#include <cstdint>
#include <optional>
#include <string>

#include "talus/kinematics/foot_side.hpp"
#include "talus/sessions/run_outcome.hpp"

namespace talus::sessions {

/// What a run played: a plan, or a jog (the platform moved by hand, one axis at a time; its frozen "plan" is
/// the jog's settings, {"name": "Jog", "jog": {...}}, not a plan file).
enum class RunKind { kPlan, kJog };
/// "plan", "jog".
std::string_view run_kind_name(RunKind kind);
std::optional<RunKind> run_kind_from_name(std::string_view name);

/// What begin_run needs.
struct NewRun {
    std::int64_t patient_id = 0;
    std::optional<std::int64_t> plan_id;                       // when the plan was saved in the store
    std::string plan_json;                                     // plan_to_json(plan)
    std::string profile_json;                                  // kinematics::device_profile_to_json(profile)
    std::string device;                                        // "sim", "serial:/dev/ttyUSB0", ...
    kinematics::FootSide side = kinematics::FootSide::kRight;  // the foot the plan was mirrored onto
    RunKind kind = RunKind::kPlan;
};

struct RunRecord {
    std::int64_t id = 0;
    std::int64_t patient_id = 0;
    std::string patient_code;
    std::optional<std::int64_t> plan_id;
    std::string plan_name;
    std::string plan_json;
    std::string profile_json;
    std::string device;
    /// The foot on the platform; absent for runs logged before it was recorded, whose angles are the plan's
    /// as written (see clinical_angles_of below).
    std::optional<kinematics::FootSide> side;
    std::string started_at;  // ISO 8601 UTC
    std::optional<std::string> ended_at;
    /// Absent while running, or when the program died before finishing the run (an interrupted run).
    std::optional<RunOutcome> outcome;
    std::int64_t sample_count = 0;
    /// The user who started it; none for runs before accounts, or on a database without them.
    std::optional<std::string> user_name;
    RunKind kind = RunKind::kPlan;
};

/// A logged angle triple (the platform's) as the foot's clinical angles: mirrored back by the run's foot, or
/// as logged for a run from before the foot was recorded.
inline kinematics::Angles clinical_angles_of(const RunRecord& run, const kinematics::Angles& platform_rad) {
    return run.side ? kinematics::clinical_angles(platform_rad, *run.side) : platform_rad;
}

}  // namespace talus::sessions
