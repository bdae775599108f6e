#pragma once
// A frame the host sent, as the driver remembers it until the device answers it.
#include <chrono>
#include <cstdint>
#include <string>

#include "talus/kinematics/pose.hpp"

namespace talus::device {

enum class FrameKind : char {
    kHome = 'H',
    kSetpoint = 'S',
    kHeartbeat = 'B',
    kEmergencyStop = 'E',
    kReset = 'R',
    kTimedSetpoint = 'T',  // version 2: queued for a device time
    kCut = 'K',            // version 2: the queue's future discarded
    kHold = 'A',           // version 3: hold where the legs are (a motion ended, an emergency stop released)
};

/// A setpoint of either kind: its answer is checked against what was asked.
inline bool is_setpoint(FrameKind kind) {
    return kind == FrameKind::kSetpoint || kind == FrameKind::kTimedSetpoint;
}

/// "home", "setpoint", "heartbeat", "emergency stop", "reset".
std::string frame_kind_name(FrameKind kind);

struct SentFrame {
    std::uint32_t sequence = 0;
    FrameKind kind = FrameKind::kHeartbeat;
    std::chrono::steady_clock::time_point sent_at{};
    /// For a setpoint: its session time (a timed setpoint's: device time) and the lengths it asked for.
    double time_s = 0.0;
    kinematics::LegLengths lengths_m = kinematics::LegLengths::Zero();
    /// What the caller calls this frame (the streamer: the logged sample's sequence); -1 when nothing.
    std::int64_t reference = -1;
};

/// "setpoint 41 (frame 212)" or "heartbeat (frame 7)": how a reason names a frame.
std::string describe_frame(const SentFrame& frame);

}  // namespace talus::device
