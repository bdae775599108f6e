#pragma once
// The codes of the events the console words in the clinician's language (RunEvent::code), each with the
// args it carries. A code, once logged, keeps its meaning and its args: old runs are worded by it.
// Angles are in degrees; a foot's angles are its clinical ones (abduction, dorsiflexion, eversion), a
// platform's are psi, theta, phi before mirroring for the run's foot.
#include <string>
#include <string_view>

namespace talus::sessions::event_code {

// ---- The streamer's ----
/// percent: the playback speed the run started at, in % of the plan's.
inline constexpr std::string_view kSpeedAtStart = "speed_at_start";
/// percent, was_percent, plan_time_s: the clinician changed the speed.
inline constexpr std::string_view kSpeedChanged = "speed_changed";
/// plan_time_s: a pause began, or the run resumed, at that point of the plan.
inline constexpr std::string_view kPausedAt = "paused_at";
inline constexpr std::string_view kResumedAt = "resumed_at";
/// before_motion ("yes" when nothing of the plan had moved yet): the clinician pressed Stop (or the clinic
/// stopped the run for them: a pain stop is logged first with its own code).
inline constexpr std::string_view kStoppedByUser = "stopped_by_user";
/// error (the store's words), before_motion: the log could not be written, so the run stopped.
inline constexpr std::string_view kStoppedLogFailure = "stopped_log_failure";
/// A stopped run is back at neutral.
inline constexpr std::string_view kStoppedAtNeutral = "stopped_at_neutral";
/// The plan played to its end.
inline constexpr std::string_view kCompleted = "completed";
/// The emergency stop was pressed.
inline constexpr std::string_view kEmergencyStopByUser = "emergency_stop_by_user";
/// reason (the device layer's words, for the engineer) and cause, one of the fault_cause names below, with
/// that cause's args: a fault halted the platform.
inline constexpr std::string_view kDeviceFault = "device_fault";

/// The cause of a device_fault, and the args each adds.
namespace fault_cause {
/// fault_bits (the device's latched bits by their protocol names, "actuator_stall, hardware_stop").
inline constexpr std::string_view kDeviceFaults = "device_faults";
/// The device halted itself without saying why.
inline constexpr std::string_view kDeviceHalted = "device_halted";
/// The device's answer could not be believed (lengths, clock or state the host cannot accept).
inline constexpr std::string_view kDeviceAnswer = "device_answer";
/// The safety limiter refused a command and halted the device: it never left the console.
inline constexpr std::string_view kLimiter = "limiter";
/// The connection to the device failed.
inline constexpr std::string_view kLink = "link";
/// waited_ms, bound_ms (when known): the device stopped answering in time.
inline constexpr std::string_view kNoAnswer = "no_answer";
/// actuator (1-3), error_mm, bound_mm: an actuator did not follow its command.
inline constexpr std::string_view kNotFollowing = "not_following";
/// actuator (1-3), commanded_mm, followed_percent: the leg's measured motion was not the commanded one
/// (a motion too small for the tracking bound, on a platform that did not move).
inline constexpr std::string_view kMotionNotFollowed = "motion_not_followed";
/// waited_ms, bound_ms: the device did not say it holds at the motion's last setpoint in time.
inline constexpr std::string_view kNotSettled = "not_settled";
/// The host fell behind the device's timed queue.
inline constexpr std::string_view kQueueRanDry = "queue_ran_dry";
/// timeout_s: homing did not finish in time.
inline constexpr std::string_view kHomingTimeout = "homing_timeout";
/// The platform's pose could not be told from its measured lengths.
inline constexpr std::string_view kPoseUnknown = "pose_unknown";
/// The device's clock was not known when a timed setpoint had to be queued.
inline constexpr std::string_view kClockUnknown = "clock_unknown";
/// The device cannot play the run as it was set up (its rate, its queue); the reason says how.
inline constexpr std::string_view kSetup = "setup";
/// The program itself failed (an exception); the reason says where.
inline constexpr std::string_view kProgram = "program";
/// why ("no_answer", "not_halted", "not_sent", "link_lost"), waited_ms, bound_ms, state (not_halted: what the
/// device claimed), halted_for (the outcome the halt was made for), halted_for_cause (that fault's cause):
/// the host halted the device and the device did not confirm it. The platform may still move: the most
/// urgent thing the console says (use the hardware stop).
inline constexpr std::string_view kHaltUnconfirmed = "halt_unconfirmed";
}  // namespace fault_cause
/// A jog ended before it moved.
inline constexpr std::string_view kJogEndedBeforeStart = "jog_ended_before_start";
/// psi_deg, theta_deg, phi_deg: the platform's pose where a jog ended.
inline constexpr std::string_view kJogEndedAt = "jog_ended_at";

// ---- The clinic's ----
/// side ("left", "right"): the foot on the platform, which the plan is mirrored for.
inline constexpr std::string_view kFootOnPlatform = "foot_on_platform";
/// side, injured_side: the foot on the platform is not the injured side recorded; confirmed.
inline constexpr std::string_view kFootNotInjuredSide = "foot_not_injured_side";
/// side, side_confirmed, strapped, limits_confirmed ("yes"/"no"), pain_before (0-10, absent: not rated).
inline constexpr std::string_view kChecklist = "checklist";
/// error: the pain before the run is in the checklist event but not in its own record.
inline constexpr std::string_view kPainBeforeNotStored = "pain_before_not_stored";
/// commanded_abduction_deg, commanded_dorsiflexion_deg, commanded_eversion_deg, and the measured_* three
/// when the device had just reported the pose: the Pain button, where the foot was.
inline constexpr std::string_view kPainPressed = "pain_pressed";
/// rating: the rating recorded for that press.
inline constexpr std::string_view kPainRated = "pain_rated";
/// rating, stop_at: the rating reached the patient's stop rule; the session stops.
inline constexpr std::string_view kPainStopRuleReached = "pain_stop_rule_reached";
/// from, to (the profiles' names), looser (how many limits got looser): confirmed by the clinician.
inline constexpr std::string_view kProfileLoosened = "profile_loosened";
/// speed_deg_s, side: a jog began.
inline constexpr std::string_view kJogStarted = "jog_started";
/// direction (jog_direction's name: "dorsiflexion", ...), angle_deg (the foot's, measured).
inline constexpr std::string_view kRangeMarked = "range_marked";
/// The emergency stop the program made as it closed (the console's window went, or a streamer was destroyed)
/// while the run played: nobody pressed it.
inline constexpr std::string_view kHaltedAsTheProgramClosed = "halted_as_the_program_closed";
/// error: the run was opened but its log could not be, so it never started.
inline constexpr std::string_view kNotStartedLogUnavailable = "not_started_log_unavailable";

/// A number as an arg: the shortest text that reads back as the same double.
std::string number_arg(double value);
/// "yes" or "no".
inline std::string yes_no_arg(bool value) {
    return value ? "yes" : "no";
}

}  // namespace talus::sessions::event_code
