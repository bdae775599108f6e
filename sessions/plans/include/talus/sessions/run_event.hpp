#pragma once
// What happened during a run besides the samples: pauses, stops, faults and the clinician's notes.
#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <string_view>

namespace talus::sessions {

/// kNote: what the clinician and the clinic noted (the foot on the platform, a looser profile confirmed,
/// the run completed). kSpeed: the clinician changed the playback speed (the live speed override); its
/// message says to what. kDevice: an engineer's note from the device layer (the connection, the pacing
/// thread, the protocol and the device's clock, homing, the device's state changes, what the host did not
/// believe): kept whole with the run, shown to clinicians only on asking (the Replay screen's device
/// details, the report's last section). Runs logged before kDevice existed have these as kNote.
/// kPain: the Pain button was pressed, or a pain rating reached the patient's stop rule.
enum class EventKind { kPause, kResume, kStop, kEmergencyStop, kFault, kNote, kSpeed, kDevice, kPain };
/// "pause", "resume", "stop", "emergency_stop", "fault", "note", "speed", "device", "pain".
std::string_view event_kind_name(EventKind kind);
std::optional<EventKind> event_kind_from_name(std::string_view name);

/// An event's values by name, for its code's wording: numbers as text in the C locale ("12.5"), names as
/// the plan file and the CLI spell them ("left", "dorsiflexion").
using EventArgs = std::map<std::string, std::string, std::less<>>;

/// Kept twice over: `message` in English, for the CLI, the log and events logged before codes were kept;
/// and, for what the console words in the clinician's language, `code` (run_event_code.hpp) with `args`.
/// A clinician's own note and the device layer's engineering notes have no code: their message is their
/// only wording.
struct RunEvent {
    double t_s = 0.0;  // run time, on the same clock as the samples
    EventKind kind = EventKind::kNote;
    std::string message{};  // the fault's reason, the note's text, ...
    std::string code{};
    EventArgs args{};
    bool operator==(const RunEvent&) const = default;
};

}  // namespace talus::sessions
