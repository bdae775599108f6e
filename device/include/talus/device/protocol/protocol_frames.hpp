#pragma once
// The frames of the talus line protocol (device/PROTOCOL.md), as values. Lengths are integer micrometres and
// times integer microseconds on the wire, so no frame depends on how either side prints a double.
#include <array>
#include <cstdint>
#include <string>
#include <variant>

namespace talus::device::protocol {

/// The newest version this program speaks, and the oldest it still accepts. A device announces its own
/// version in its capabilities frame; version 2 adds the timed queue (TimedSetpointFrame, CutFrame), version
/// 3 the hold in place (HoldFrame: end a motion of setpoints, or release an emergency stop, and hold there).
constexpr int kVersion = 3;
constexpr int kOldestVersion = 1;
constexpr int kTimedQueueVersion = 2;
constexpr int kHoldInPlaceVersion = 3;
/// A frame longer than this is garbage by definition: the receiver drops it and reports a format error.
constexpr std::size_t kMaxFrameBytes = 160;

using Micrometres = std::array<std::int64_t, 3>;

// Host to device. Every one carries a sequence number one above the previous frame's.
struct QueryFrame {  // Q: tell me your capabilities
    std::uint32_t sequence = 0;
};
struct HomeFrame {  // H: run the homing move
    std::uint32_t sequence = 0;
};
struct SetpointFrame {  // S: reach these lengths
    std::uint32_t sequence = 0;
    std::int64_t time_us = 0;
    Micrometres lengths_um{};
};
struct TimedSetpointFrame {  // T (version 2): be at these lengths at device time time_us (queued)
    std::uint32_t sequence = 0;
    std::int64_t time_us = 0;  // on the device's own clock
    Micrometres lengths_um{};
    bool last = false;  // the end of a motion: the device holds here once it has executed it
};
struct CutFrame {  // K (version 2): discard every queued setpoint timed after after_us
    std::uint32_t sequence = 0;
    std::int64_t after_us = 0;
};
struct HeartbeatFrame {  // B: I am here; answer with feedback
    std::uint32_t sequence = 0;
};
struct EmergencyStopFrame {  // E: halt now
    std::uint32_t sequence = 0;
};
struct ResetFrame {  // R: clear latched faults and the emergency stop; a new home is needed
    std::uint32_t sequence = 0;
};
struct HoldFrame {  // A (version 3): end a motion of setpoints, or release an emergency stop with no latched
                   // fault, and hold where the legs are (ready)
    std::uint32_t sequence = 0;
};

// Device to host. Each names the host frame it answers.
struct CapabilitiesFrame {  // C
    std::uint32_t acknowledged = 0;
    int version = kVersion;
    std::int64_t max_rate_hz = 0;
    std::int64_t stroke_min_um = 0;
    std::int64_t stroke_max_um = 0;
    std::int64_t max_speed_um_s = 0;
    Micrometres home_um{};
    std::string firmware;  // no ',' '*' '$' or control characters
    // Version 2 and later only (absent from a version 1 frame):
    std::int64_t queue_depth = 0;      // timed setpoints the device can hold
    std::int64_t control_rate_hz = 0;  // how often it interpolates its queue
};
struct FeedbackFrame {  // F
    std::uint32_t acknowledged = 0;
    std::int64_t time_us = 0;
    Micrometres measured_um{};
    char state = 'I';          // a DeviceState letter
    std::uint32_t faults = 0;  // fault_bit values, hex on the wire
};
struct ErrorFrame {  // X
    std::uint32_t acknowledged = 0;
    std::string code;  // CRC, FORMAT, TYPE, SEQ, STATE, LIMIT
    std::string text;  // no ',' '*' '$' or control characters
};

using Frame =
    std::variant<QueryFrame, HomeFrame, SetpointFrame, HeartbeatFrame, EmergencyStopFrame, ResetFrame,
                 CapabilitiesFrame, FeedbackFrame, ErrorFrame, TimedSetpointFrame, CutFrame, HoldFrame>;

}  // namespace talus::device::protocol
